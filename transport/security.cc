#include "transport/security.h"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <stdexcept>
#include <utility>

#include "transport/host_network.h"
#include "transport/topics.h"
#include "transport/transport.h"

namespace flam::transport {
namespace {

constexpr std::pair<Role, std::string_view> kRoleNames[] = {
    {Role::kActor, "actor"},
    {Role::kReward, "reward"},
    {Role::kLearner, "learner"},
    {Role::kMonitor, "monitor"},
};

// OMG governance protection kinds.
std::string_view ProtectionKind(std::string_view kind) {
  if (kind == "none") return "NONE";
  if (kind == "sign") return "SIGN";
  if (kind == "encrypt") return "ENCRYPT";
  throw std::invalid_argument(
      fmt::format("protection kind '{}': allowed are none, sign, encrypt", kind));
}

// `text` with the five XML special characters escaped.
std::string XmlEscaped(std::string_view text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string TopicList(const std::vector<std::string_view>& topics) {
  std::string out;
  for (const auto topic : topics) out += fmt::format("<topic>{}</topic>", topic);
  return out;
}

// The XML preamble both documents share (OMG DDS-Security 1.1 schemas).
constexpr std::string_view kHeader =
    "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
    "xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-SECURITY/20170901/{0}.xsd\">\n";

}  // namespace

Role ParseRole(std::string_view name) {
  for (const auto& [role, role_name] : kRoleNames) {
    if (role_name == name) return role;
  }
  throw std::invalid_argument(
      fmt::format("role '{}': allowed are actor, reward, learner, monitor", name));
}

std::string_view RoleName(Role role) {
  for (const auto& [r, name] : kRoleNames) {
    if (r == role) return name;
  }
  return "?";
}

void CheckSecurityFiles(const SecurityConfig& config) {
  if (!config.enable) return;
  const std::pair<std::string_view, const std::string*> files[] = {
      {"identity_ca", &config.identity_ca}, {"permissions_ca", &config.permissions_ca},
      {"certificate", &config.certificate}, {"private_key", &config.private_key},
      {"governance", &config.governance},   {"permissions", &config.permissions},
  };
  for (const auto& [key, path] : files) {
    if (path->empty()) {
      throw TransportError(fmt::format(
          "transport.security.{} is not set: with transport.security.enable every process needs "
          "the run's CA certificates, its own certificate, key and signed permissions, and the "
          "signed governance (deploy/flam makes them; docs/security.md)",
          key));
    }
    // Both vendors take the files as "file:" URIs, which end at nothing but the string's end.
    if (std::ifstream in(*path); !in || in.peek() == std::ifstream::traits_type::eof()) {
      throw TransportError(
          fmt::format("transport.security.{} '{}': cannot read the file, or it is "
                      "empty",
                      key, *path));
    }
  }
}

std::string RefusedHint(const SecurityConfig& config) {
  if (!config.enable) return {};
  return fmt::format(
      "; with DDS-Security: check that certificate '{}' was issued by identity_ca '{}', matches "
      "private_key '{}' and is valid now, and that governance '{}' and permissions '{}' were "
      "signed by permissions_ca '{}' and name this certificate's subject",
      config.certificate, config.identity_ca, config.private_key, config.governance,
      config.permissions, config.permissions_ca);
}

std::string DeniedHint(const SecurityConfig& config) {
  if (!config.enable) return {};
  return fmt::format(
      "; with DDS-Security: the permissions '{}' of this process do not grant it (a process "
      "runs with the certificate and permissions of its own role; docs/security.md)",
      config.permissions);
}

RoleGrants GrantsOf(Role role) {
  // Everyone that runs publishes its status; the monitor only reads it, and actors read the
  // learner's (actors/actor/actor.cc: learner_status).
  switch (role) {
    case Role::kActor:
      return {{kSegmentsTopic, kStatusTopic}, {kWeightsTopic, kStatusTopic}};
    case Role::kReward:
      return {{kLabelledTopic, kStatusTopic}, {kSegmentsTopic}};
    case Role::kLearner:
      return {{kWeightsTopic, kStatusTopic}, {kLabelledTopic}};
    case Role::kMonitor:
      return {{}, {kStatusTopic}};
  }
  return {};
}

std::string GovernanceXml(int domain, const SecurityConfig& config) {
  const auto discovery = ProtectionKind(config.discovery);
  const auto liveliness = ProtectionKind(config.liveliness);
  const auto data = ProtectionKind(config.data);
  // Submessages are signed whenever the data is protected at all, so that neither a sample's
  // header (sequence numbers, writer) nor its payload can be changed on the way.
  const std::string_view metadata = config.data == "none" ? "NONE" : "SIGN";
  return fmt::format(
      fmt::runtime(
          std::string(kHeader) +
          "<domain_access_rules>\n"
          "<domain_rule>\n"
          "<domains><id>{1}</id></domains>\n"
          "<allow_unauthenticated_participants>false</allow_unauthenticated_participants>\n"
          "<enable_join_access_control>true</enable_join_access_control>\n"
          "<discovery_protection_kind>{2}</discovery_protection_kind>\n"
          "<liveliness_protection_kind>{3}</liveliness_protection_kind>\n"
          "<rtps_protection_kind>NONE</rtps_protection_kind>\n"
          "<topic_access_rules>\n"
          "<topic_rule>\n"
          "<topic_expression>*</topic_expression>\n"
          "<enable_discovery_protection>{6}</enable_discovery_protection>\n"
          "<enable_liveliness_protection>{7}</enable_liveliness_protection>\n"
          "<enable_read_access_control>true</enable_read_access_control>\n"
          "<enable_write_access_control>true</enable_write_access_control>\n"
          "<metadata_protection_kind>{4}</metadata_protection_kind>\n"
          "<data_protection_kind>{5}</data_protection_kind>\n"
          "</topic_rule>\n"
          "</topic_access_rules>\n"
          "</domain_rule>\n"
          "</domain_access_rules>\n"
          "</dds>\n"),
      "omg_shared_ca_governance", domain, discovery, liveliness, metadata, data,
      discovery == "NONE" ? "false" : "true", liveliness == "NONE" ? "false" : "true");
}

std::string PermissionsXml(std::string_view subject, Role role, int domain, std::string_view run,
                           std::string_view not_before, std::string_view not_after) {
  // A run name holds no wildcard, so the partition is literal and grants no other run.
  if (!IsRunName(run)) {
    throw std::invalid_argument(
        fmt::format("run name '{}': 1 to 64 characters of [A-Za-z0-9_.-]", run));
  }
  if (subject.empty()) throw std::invalid_argument("permissions: the subject name is empty");
  const RoleGrants grants = GrantsOf(role);
  const std::string partition =
      fmt::format("<partitions><partition>{}</partition></partitions>", run);
  std::string rules;
  if (!grants.publish.empty()) {
    rules += fmt::format("<publish><topics>{}</topics>{}</publish>\n", TopicList(grants.publish),
                         partition);
  }
  if (!grants.subscribe.empty()) {
    rules += fmt::format("<subscribe><topics>{}</topics>{}</subscribe>\n",
                         TopicList(grants.subscribe), partition);
  }
  return fmt::format(
      fmt::runtime(std::string(kHeader) +
                   "<permissions>\n"
                   "<grant name=\"{1}\">\n"
                   "<subject_name>{2}</subject_name>\n"
                   "<validity><not_before>{3}</not_before><not_after>{4}</not_after></validity>\n"
                   "<allow_rule>\n"
                   "<domains><id>{5}</id></domains>\n"
                   "{6}"
                   "</allow_rule>\n"
                   "<default>DENY</default>\n"
                   "</grant>\n"
                   "</permissions>\n"
                   "</dds>\n"),
      "omg_shared_ca_permissions", RoleName(role), XmlEscaped(subject), not_before, not_after,
      domain, rules);
}

}  // namespace flam::transport
