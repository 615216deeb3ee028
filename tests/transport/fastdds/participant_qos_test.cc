#include "transport/fastdds/participant_qos.h"

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <gtest/gtest.h>

#include <sstream>

#include "transport/topics.h"

namespace flam::transport::fastdds {
namespace {

namespace rtps = eprosima::fastrtps::rtps;
using eprosima::fastdds::rtps::UDPv4TransportDescriptor;

const UDPv4TransportDescriptor& OnlyUdpTransport(
    const eprosima::fastdds::dds::DomainParticipantQos& qos) {
  EXPECT_EQ(qos.transport().user_transports.size(), 1u);
  const auto* udp =
      dynamic_cast<const UDPv4TransportDescriptor*>(qos.transport().user_transports.at(0).get());
  EXPECT_NE(udp, nullptr) << "the only transport must be UDPv4";
  return *udp;
}

TEST(ParticipantQosTest, UsesOnlyUdpWithLargeBuffersAndNoSharedMemory) {
  const auto qos = MakeParticipantQos(TransportConfig{});
  EXPECT_FALSE(qos.transport().use_builtin_transports);
  const auto& udp = OnlyUdpTransport(qos);
  EXPECT_EQ(udp.sendBufferSize, 4u << 20);  // docs/transport.md §9: 4 MB
  EXPECT_EQ(udp.receiveBufferSize, 4u << 20);
  EXPECT_EQ(udp.maxMessageSize, 65500u);
  EXPECT_EQ(udp.maxInitialPeersRange, 64u);  // default 4 finds only four processes per host
}

TEST(ParticipantQosTest, WritersPiggybackHeartbeatsUnlessConfiguredNotTo) {
  TransportConfig config;
  const auto spec = DefaultTopic<msg::TrajectorySegment>();
  EXPECT_FALSE(MakeDataWriterQos(spec, config).reliable_writer_qos().disable_heartbeat_piggyback);
  config.heartbeat_piggyback = false;
  config.heartbeat_ms = 5;
  const auto qos = MakeDataWriterQos(spec, config);
  EXPECT_TRUE(qos.reliable_writer_qos().disable_heartbeat_piggyback);
  EXPECT_EQ(qos.reliable_writer_qos().times.heartbeatPeriod.seconds, 0);
  EXPECT_EQ(qos.reliable_writer_qos().times.heartbeatPeriod.nanosec, 5'000'000u);
}

// docs/transport.md §3: 1 ms of nack suppression instead of Fast DDS's 0, on every writer.
TEST(ParticipantQosTest, WritersTreatASampleJustSentAsInFlightForAMillisecond) {
  const TransportConfig config;
  for (const auto& qos : {MakeDataWriterQos(DefaultTopic<msg::TrajectorySegment>(), config),
                          MakeDataWriterQos(DefaultTopic<msg::PolicyWeights>(), config)}) {
    const auto& nack = qos.reliable_writer_qos().times.nackSupressionDuration;
    EXPECT_EQ(nack.seconds, 0);
    EXPECT_EQ(nack.nanosec, 1'000'000u);
  }
}

TEST(ParticipantQosTest, SharedMemoryIsAddedBesideUdpAndAnnouncesItsOwnLocators) {
  TransportConfig config;
  config.shared_memory = true;
  config.shared_memory_segment_mb = 8;
  const auto qos = MakeParticipantQos(config);
  ASSERT_EQ(qos.transport().user_transports.size(), 2u);
  const auto* shm = dynamic_cast<const eprosima::fastdds::rtps::SharedMemTransportDescriptor*>(
      qos.transport().user_transports.at(0).get());
  ASSERT_NE(shm, nullptr) << "the first transport must be shared memory";
  EXPECT_EQ(shm->segment_size(), 8u << 20);
  EXPECT_NE(
      dynamic_cast<const UDPv4TransportDescriptor*>(qos.transport().user_transports.at(1).get()),
      nullptr);
  // Discovery stays on loopback UDP; data locators are left to the transports (one each).
  ASSERT_EQ(qos.wire_protocol().builtin.metatrafficUnicastLocatorList.size(), 1u);
  EXPECT_TRUE(qos.wire_protocol().default_unicast_locator_list.empty());
  EXPECT_TRUE(qos.wire_protocol().default_multicast_locator_list.empty());
}

TEST(ParticipantQosTest, DefaultsKeepDiscoveryOnLoopbackUnicast) {
  const auto qos = MakeParticipantQos(TransportConfig{});
  const auto& udp = OnlyUdpTransport(qos);
  EXPECT_EQ(udp.interfaceWhiteList, std::vector<std::string>{"127.0.0.1"});
  const auto& builtin = qos.wire_protocol().builtin;
  EXPECT_TRUE(builtin.metatrafficMulticastLocatorList.empty());
  ASSERT_EQ(builtin.metatrafficUnicastLocatorList.size(), 1u);
  EXPECT_EQ(rtps::IPLocator::ip_to_string(*builtin.metatrafficUnicastLocatorList.begin()),
            "127.0.0.1");
  ASSERT_EQ(builtin.initialPeersList.size(), 1u);
  const rtps::Locator_t peer = *builtin.initialPeersList.begin();
  EXPECT_EQ(rtps::IPLocator::ip_to_string(peer), "127.0.0.1");
  EXPECT_EQ(peer.port, 0u) << "port 0 makes Fast DDS probe maxInitialPeersRange ports";
  EXPECT_FALSE(builtin.typelookup_config.use_client);
  EXPECT_FALSE(builtin.typelookup_config.use_server);
  EXPECT_EQ(builtin.discovery_config.discoveryProtocol, rtps::DiscoveryProtocol_t::SIMPLE);
}

TEST(ParticipantQosTest, MulticastWithPeersAnnouncesToTheDomainGroupToo) {
  TransportConfig config;
  config.multicast = true;
  config.interface = "";
  config.domain = 3;
  config.peers = {"10.200.0.2"};
  const auto qos = MakeParticipantQos(config);
  EXPECT_TRUE(OnlyUdpTransport(qos).interfaceWhiteList.empty());
  std::vector<std::string> peers;
  for (const auto& l : qos.wire_protocol().builtin.initialPeersList) {
    peers.push_back(rtps::IPLocator::ip_to_string(l) + ":" + std::to_string(l.port));
  }
  EXPECT_EQ(peers, (std::vector<std::string>{"10.200.0.2:0", "239.255.0.1:8150"}));  // 7400+250*3
}

TEST(ParticipantQosTest, ADiscoveryServerMakesTheParticipantItsClient) {
  TransportConfig config;
  config.discovery_server = "10.200.0.1:11811";
  const auto qos = MakeParticipantQos(config);
  const auto& discovery = qos.wire_protocol().builtin.discovery_config;
  EXPECT_EQ(discovery.discoveryProtocol, rtps::DiscoveryProtocol_t::CLIENT);
  ASSERT_EQ(discovery.m_DiscoveryServers.size(), 1u);
  const auto& server = discovery.m_DiscoveryServers.front();
  std::ostringstream prefix;
  prefix << server.guidPrefix;
  // Server id 0's prefix, docs/transport.md §11.
  EXPECT_EQ(prefix.str(), "44.53.00.5f.45.50.52.4f.53.49.4d.41");
  ASSERT_EQ(server.metatrafficUnicastLocatorList.size(), 1u);
  const rtps::Locator_t locator = *server.metatrafficUnicastLocatorList.begin();
  EXPECT_EQ(rtps::IPLocator::ip_to_string(locator), "10.200.0.1");
  EXPECT_EQ(locator.port, 11811u);
}

TEST(ParticipantQosTest, AnUnknownInterfaceIsAnError) {
  TransportConfig config;
  config.interface = "nosuch0";
  EXPECT_THROW(MakeParticipantQos(config), TransportError);
}

}  // namespace
}  // namespace flam::transport::fastdds
