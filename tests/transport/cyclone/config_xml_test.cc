#include "transport/cyclone/config_xml.h"

#include <dds/dds.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/transport/test_samples.h"
#include "transport/host_network.h"

namespace flam::transport::cyclone {
namespace {

bool Contains(const std::string& text, std::string_view needle) {
  return text.find(needle) != std::string::npos;
}

TEST(ConfigXmlTest, DefaultsPinLoopbackUnicastAndTheLargeSampleTuning) {
  const std::string xml = MakeConfigXml(TransportConfig{}, {});
  EXPECT_TRUE(Contains(xml, "<NetworkInterface name=\"lo\"/>")) << xml;
  EXPECT_TRUE(Contains(xml, "<AllowMulticast>false</AllowMulticast>")) << xml;
  EXPECT_TRUE(Contains(xml, "<Peer address=\"127.0.0.1\"/>")) << xml;
  EXPECT_TRUE(Contains(xml, "<ParticipantIndex>auto</ParticipantIndex>")) << xml;
  EXPECT_TRUE(Contains(xml, "<MaxAutoParticipantIndex>63</MaxAutoParticipantIndex>")) << xml;
  EXPECT_TRUE(Contains(xml, "<MaxMessageSize>65500B</MaxMessageSize>")) << xml;
  EXPECT_TRUE(Contains(xml, "<FragmentSize>63KiB</FragmentSize>")) << xml;
  EXPECT_TRUE(Contains(xml, "<WhcHigh>64MiB</WhcHigh>")) << xml;
  EXPECT_FALSE(Contains(xml, "Tracing")) << xml;
}

TEST(ConfigXmlTest, MulticastOnAllInterfacesWithSeveralPeers) {
  TransportConfig config;
  config.interface = "";
  config.multicast = true;
  config.peers = {"10.200.0.1", "10.200.0.2"};
  const std::string xml = MakeConfigXml(config, {});
  EXPECT_TRUE(Contains(xml, "<NetworkInterface autodetermine=\"true\"/>")) << xml;
  EXPECT_TRUE(Contains(xml, "<AllowMulticast>true</AllowMulticast>")) << xml;
  EXPECT_TRUE(Contains(xml, "<Peers><Peer address=\"10.200.0.1\"/><Peer address=\"10.200.0.2\"/>"))
      << xml;
}

TEST(ConfigXmlTest, TheBufferMinimumIsCappedByTheKernelLimitButTheRequestIsKept) {
  ConfigXmlOptions options;
  options.rmem_max = 1 << 20;
  options.wmem_max = 8 << 20;
  const std::string xml = MakeConfigXml(TransportConfig{}, options);
  EXPECT_TRUE(Contains(xml, "<SocketReceiveBufferSize min=\"1048576B\" max=\"4194304B\"/>")) << xml;
  EXPECT_TRUE(Contains(xml, "<SocketSendBufferSize min=\"4194304B\" max=\"4194304B\"/>")) << xml;
}

TEST(ConfigXmlTest, TraceFileNamesMustNotBreakTheXml) {
  ConfigXmlOptions options;
  options.trace_file = "/tmp/a<b";
  EXPECT_THROW(MakeConfigXml(TransportConfig{}, options), TransportError);
}

// Cyclone itself reports what it made of the XML: how to check a setting (docs/transport.md §9).
TEST(ConfigXmlTest, CycloneAppliesEveryGeneratedSetting) {
  const auto trace = std::filesystem::temp_directory_path() /
                     ("flam_config_xml_test." + std::to_string(getpid()) + ".log");
  ConfigXmlOptions options;
  options.rmem_max = ReadRmemMax();
  options.wmem_max = ReadWmemMax();
  options.trace_file = trace.string();
  const int domain_id = testing::kTestDomain + 1;
  const dds_entity_t domain =
      dds_create_domain(domain_id, MakeConfigXml(TransportConfig{}, options).c_str());
  ASSERT_GT(domain, 0) << dds_strretcode(domain);
  ASSERT_EQ(dds_delete(domain), DDS_RETCODE_OK);
  std::ifstream in(trace);
  std::stringstream text;
  text << in.rdbuf();
  std::filesystem::remove(trace);
  const std::string log = text.str();
  EXPECT_TRUE(Contains(log, "Domain/General/Interfaces/NetworkInterface[@name]: lo")) << log;
  EXPECT_TRUE(Contains(log, "Domain/General/AllowMulticast/#text: false")) << log;
  EXPECT_TRUE(Contains(log, "Domain/General/MaxMessageSize/#text: 65500 B")) << log;
  EXPECT_TRUE(Contains(log, "Domain/General/FragmentSize/#text: 63 KiB")) << log;
  EXPECT_TRUE(Contains(log, "Domain/Discovery/Peers/Peer[@Address]: 127.0.0.1")) << log;
  EXPECT_TRUE(Contains(log, "Domain/Discovery/ParticipantIndex/#text: auto")) << log;
  EXPECT_TRUE(Contains(log, "Domain/Discovery/MaxAutoParticipantIndex/#text: 63")) << log;
  EXPECT_TRUE(Contains(log, "Domain/Internal/SocketReceiveBufferSize[@max]: 4 MiB")) << log;
  EXPECT_TRUE(Contains(log, "Domain/Internal/SocketSendBufferSize[@max]: 4 MiB")) << log;
  EXPECT_TRUE(Contains(log, "Domain/Internal/Watermarks/WhcHigh/#text: 64 MiB")) << log;
  EXPECT_TRUE(Contains(log, "selected interfaces: lo ")) << log;
  EXPECT_FALSE(Contains(log, "selected interfaces: eth0")) << log;
}

}  // namespace
}  // namespace flam::transport::cyclone
