#include "transport/host_network.h"

#include <gtest/gtest.h>

namespace flam::transport {
namespace {

// Throws TransportError whose message contains `needle`.
#define EXPECT_TRANSPORT_ERROR(statement, needle)                                   \
  do {                                                                              \
    try {                                                                           \
      statement;                                                                    \
      ADD_FAILURE() << "no TransportError from " #statement;                        \
    } catch (const TransportError& e) {                                             \
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what(); \
    }                                                                               \
  } while (0)

TEST(HostNetworkTest, LoopbackResolvesByNameAndByAddress) {
  const HostInterface by_name = ResolveInterface("lo");
  EXPECT_EQ(by_name.ipv4, "127.0.0.1");
  EXPECT_TRUE(by_name.loopback);
  const HostInterface by_address = ResolveInterface("127.0.0.1");
  EXPECT_EQ(by_address.name, "lo");
}

TEST(HostNetworkTest, AnUnknownInterfaceIsAnErrorListingTheKnownOnes) {
  EXPECT_TRANSPORT_ERROR(ResolveInterface("nosuch0"), "lo (127.0.0.1)");
}

TEST(HostNetworkTest, Ipv4AddressesAreRecognised) {
  EXPECT_TRUE(IsIpv4Address("10.200.0.1"));
  EXPECT_TRUE(IsIpv4Address("127.0.0.1"));
  EXPECT_FALSE(IsIpv4Address("10.200.0"));
  EXPECT_FALSE(IsIpv4Address("localhost"));
  EXPECT_FALSE(IsIpv4Address("::1"));
  EXPECT_FALSE(IsIpv4Address(""));
}

TEST(HostNetworkTest, ServerAddressesParseIpAndPort) {
  const ServerAddress server = ParseServerAddress("k", "10.200.0.1:11811");
  EXPECT_EQ(server.ip, "10.200.0.1");
  EXPECT_EQ(server.port, 11811);
  EXPECT_TRANSPORT_ERROR(ParseServerAddress("transport.discovery_server", "10.200.0.1"),
                         "transport.discovery_server '10.200.0.1': expected ip:port");
  EXPECT_TRANSPORT_ERROR(ParseServerAddress("k", "10.200.0.1:0"), "expected ip:port");
  EXPECT_TRANSPORT_ERROR(ParseServerAddress("k", "10.200.0.1:70000"), "expected ip:port");
  EXPECT_TRANSPORT_ERROR(ParseServerAddress("k", "server:11811"), "expected ip:port");
  EXPECT_TRANSPORT_ERROR(ParseServerAddress("k", "10.0.0.1:118x"), "expected ip:port");
}

TEST(HostNetworkTest, TheDefaultConfigIsValid) { EXPECT_NO_THROW(ValidateTransportConfig({})); }

TEST(HostNetworkTest, RunNamesCannotHoldPartitionWildcards) {
  TransportConfig config;
  config.run = "exp*";
  EXPECT_TRANSPORT_ERROR(ValidateTransportConfig(config), "transport.run 'exp*'");
  config.run = "";
  EXPECT_TRANSPORT_ERROR(ValidateTransportConfig(config), "transport.run ''");
  config.run = "walk-2024.06_seed3";
  EXPECT_NO_THROW(ValidateTransportConfig(config));
}

TEST(HostNetworkTest, PeersMustBeIpv4Addresses) {
  TransportConfig config;
  config.peers = {"127.0.0.1", "host-b"};
  EXPECT_TRANSPORT_ERROR(ValidateTransportConfig(config), "'host-b' is not an IPv4 address");
}

TEST(HostNetworkTest, WithoutMulticastSomethingMustBeDiscoverable) {
  TransportConfig config;
  config.peers.clear();
  EXPECT_TRANSPORT_ERROR(ValidateTransportConfig(config),
                         "no participant could ever be discovered");
}

TEST(HostNetworkTest, TheDiscoveryServerIsFastDdsOnly) {
  TransportConfig config;
  config.discovery_server = "127.0.0.1:11811";
  EXPECT_NO_THROW(ValidateTransportConfig(config));
  config.dds = "cyclone";
  EXPECT_TRANSPORT_ERROR(ValidateTransportConfig(config), "a discovery server is Fast DDS only");
  config.dds = "fastdds";
  config.discovery_server = "127.0.0.1";
  EXPECT_TRANSPORT_ERROR(ValidateTransportConfig(config), "expected ip:port");
}

TEST(HostNetworkTest, DomainAndParticipantCountMustFitTheUdpPortRange) {
  TransportConfig config;
  config.domain = 232;
  config.max_participants_per_host = 1;
  EXPECT_EQ(HighestRtpsPort(config), 7400 + 250 * 232 + 11);  // port mapping, docs/transport.md §8
  EXPECT_NO_THROW(ValidateTransportConfig(config));
  config.max_participants_per_host = 64;
  EXPECT_TRANSPORT_ERROR(ValidateTransportConfig(config), "needs UDP ports up to 65537");
}

TEST(HostNetworkTest, MulticastNeedsAnInterfaceWithTheMulticastFlag) {
  TransportConfig config;
  config.multicast = true;
  if (ResolveInterface("lo").multicast) {
    EXPECT_NO_THROW(ValidateTransportConfig(config));
  } else {  // this host: lo has no MULTICAST flag
    EXPECT_TRANSPORT_ERROR(ValidateTransportConfig(config), "has no MULTICAST flag");
  }
}

TEST(HostNetworkTest, SocketBufferCapsAreReadFromProc) {
  const auto rmem = ReadRmemMax();
  ASSERT_TRUE(rmem.has_value());
  EXPECT_GT(*rmem, 0);
}

}  // namespace
}  // namespace flam::transport
