// The DDS-Security documents and settings (transport/security.h, docs/security.md): what each
// role is granted, what the governance asks for, and the errors that name the key.
#include "transport/security.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "transport/host_network.h"
#include "transport/transport.h"

namespace flam::transport {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::Not;

// docs/security.md §1, the table of who publishes and subscribes what.
TEST(SecurityTest, EachRoleIsGrantedExactlyItsTopics) {
  const RoleGrants actor = GrantsOf(Role::kActor);
  EXPECT_THAT(actor.publish, ElementsAre(kSegmentsTopic, kStatusTopic));
  EXPECT_THAT(actor.subscribe, ElementsAre(kWeightsTopic, kStatusTopic));
  const RoleGrants reward = GrantsOf(Role::kReward);
  EXPECT_THAT(reward.publish, ElementsAre(kLabelledTopic, kStatusTopic));
  EXPECT_THAT(reward.subscribe, ElementsAre(kSegmentsTopic));
  const RoleGrants learner = GrantsOf(Role::kLearner);
  EXPECT_THAT(learner.publish, ElementsAre(kWeightsTopic, kStatusTopic));
  EXPECT_THAT(learner.subscribe, ElementsAre(kLabelledTopic));
  const RoleGrants monitor = GrantsOf(Role::kMonitor);
  EXPECT_TRUE(monitor.publish.empty());
  EXPECT_THAT(monitor.subscribe, ElementsAre(kStatusTopic));
}

TEST(SecurityTest, RolesParseByNameAndUnknownOnesAreNamed) {
  for (const Role role : {Role::kActor, Role::kReward, Role::kLearner, Role::kMonitor}) {
    EXPECT_EQ(ParseRole(RoleName(role)), role);
  }
  try {
    ParseRole("robot");
    FAIL() << "an unknown role was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("'robot'"));
    EXPECT_THAT(e.what(), HasSubstr("actor, reward, learner, monitor"));
  }
}

TEST(SecurityTest, PermissionsGrantTheRoleOnTheRunsPartitionOnlyAndDenyTheRest) {
  const std::string xml = PermissionsXml("CN=reward-0", Role::kReward, 7, "run-a",
                                         "2026-01-01T00:00:00", "2027-01-01T00:00:00");
  EXPECT_THAT(xml, HasSubstr("<subject_name>CN=reward-0</subject_name>"));
  EXPECT_THAT(xml, HasSubstr("<domains><id>7</id></domains>"));
  EXPECT_THAT(xml, HasSubstr("<publish><topics><topic>flam/labelled</topic><topic>flam/status"
                             "</topic></topics><partitions><partition>run-a</partition>"));
  EXPECT_THAT(xml, HasSubstr("<subscribe><topics><topic>flam/segments</topic></topics>"
                             "<partitions><partition>run-a</partition>"));
  EXPECT_THAT(xml, HasSubstr("<not_before>2026-01-01T00:00:00</not_before>"));
  EXPECT_THAT(xml, HasSubstr("<default>DENY</default>"));
  EXPECT_THAT(xml, Not(HasSubstr("flam/weights")));
  // The monitor subscribes only: no publish rule at all.
  const std::string monitor = PermissionsXml("CN=monitor", Role::kMonitor, 0, "r", "a", "b");
  EXPECT_THAT(monitor, Not(HasSubstr("<publish>")));
}

TEST(SecurityTest, PermissionsEscapeTheSubjectAndRefuseWildcardRunNames) {
  const std::string xml = PermissionsXml("CN=a<b>&c", Role::kActor, 0, "r", "a", "b");
  EXPECT_THAT(xml, HasSubstr("<subject_name>CN=a&lt;b&gt;&amp;c</subject_name>"));
  EXPECT_THROW(PermissionsXml("CN=x", Role::kActor, 0, "run*", "a", "b"), std::invalid_argument);
  EXPECT_THROW(PermissionsXml("", Role::kActor, 0, "run", "a", "b"), std::invalid_argument);
}

TEST(SecurityTest, GovernanceAsksForTheConfiguredProtection) {
  SecurityConfig config;
  const std::string strict = GovernanceXml(3, config);
  EXPECT_THAT(strict, HasSubstr("<domains><id>3</id></domains>"));
  EXPECT_THAT(strict, HasSubstr("<allow_unauthenticated_participants>false"));
  EXPECT_THAT(strict, HasSubstr("<enable_join_access_control>true"));
  EXPECT_THAT(strict, HasSubstr("<discovery_protection_kind>ENCRYPT"));
  EXPECT_THAT(strict, HasSubstr("<liveliness_protection_kind>ENCRYPT"));
  EXPECT_THAT(strict, HasSubstr("<data_protection_kind>ENCRYPT"));
  EXPECT_THAT(strict, HasSubstr("<metadata_protection_kind>SIGN"));
  EXPECT_THAT(strict, HasSubstr("<enable_read_access_control>true"));
  EXPECT_THAT(strict, HasSubstr("<enable_write_access_control>true"));
  config.discovery = "none";
  config.liveliness = "sign";
  config.data = "none";
  const std::string light = GovernanceXml(3, config);
  EXPECT_THAT(light, HasSubstr("<discovery_protection_kind>NONE"));
  EXPECT_THAT(light, HasSubstr("<enable_discovery_protection>false"));
  EXPECT_THAT(light, HasSubstr("<liveliness_protection_kind>SIGN"));
  EXPECT_THAT(light, HasSubstr("<data_protection_kind>NONE"));
  EXPECT_THAT(light, HasSubstr("<metadata_protection_kind>NONE"));
  // Access control stays on whatever the protection.
  EXPECT_THAT(light, HasSubstr("<enable_read_access_control>true"));
}

TEST(SecurityTest, AMissingOrEmptyFileIsNamedByItsKey) {
  SecurityConfig config;
  EXPECT_NO_THROW(CheckSecurityFiles(config)) << "off: nothing is checked";
  config.enable = true;
  try {
    CheckSecurityFiles(config);
    FAIL() << "no files accepted";
  } catch (const TransportError& e) {
    EXPECT_THAT(e.what(), HasSubstr("transport.security.identity_ca is not set"));
  }
  const auto dir = std::filesystem::temp_directory_path() / "flam-security-test";
  std::filesystem::create_directories(dir);
  for (const char* f : {"ca.pem", "pca.pem", "cert.pem", "key.pem", "gov.p7s"}) {
    std::ofstream(dir / f) << "x";
  }
  { std::ofstream empty(dir / "empty.p7s"); }
  config.identity_ca = (dir / "ca.pem").string();
  config.permissions_ca = (dir / "pca.pem").string();
  config.certificate = (dir / "cert.pem").string();
  config.private_key = (dir / "key.pem").string();
  config.governance = (dir / "gov.p7s").string();
  config.permissions = (dir / "empty.p7s").string();
  try {
    CheckSecurityFiles(config);
    FAIL() << "an empty permissions file accepted";
  } catch (const TransportError& e) {
    EXPECT_THAT(e.what(), HasSubstr("transport.security.permissions"));
    EXPECT_THAT(e.what(), HasSubstr("empty.p7s"));
  }
  std::filesystem::remove_all(dir);
}

TEST(SecurityTest, ADiscoveryServerWithSecurityIsRefusedByName) {
  TransportConfig config;
  config.discovery_server = "127.0.0.1:11811";
  config.peers.clear();
  config.security.enable = true;
  const auto dir = std::filesystem::temp_directory_path() / "flam-security-test-ds";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "f") << "x";
  for (std::string* f :
       {&config.security.identity_ca, &config.security.permissions_ca, &config.security.certificate,
        &config.security.private_key, &config.security.governance, &config.security.permissions}) {
    *f = (dir / "f").string();
  }
  try {
    ValidateTransportConfig(config);
    FAIL() << "a discovery server with security was accepted";
  } catch (const TransportError& e) {
    EXPECT_THAT(e.what(), HasSubstr("transport.discovery_server"));
    EXPECT_THAT(e.what(), HasSubstr("transport.security.enable"));
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace flam::transport
