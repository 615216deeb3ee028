#include "transport/fastdds/participant_qos.h"

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>

#include "transport/host_network.h"

namespace flam::transport::fastdds {

namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {

rtps::Locator_t UdpLocator(const std::string& ip, uint32_t port) {
  rtps::Locator_t locator;
  locator.kind = LOCATOR_KIND_UDPv4;
  rtps::IPLocator::setIPv4(locator, ip);
  locator.port = port;  // 0: Fast DDS fills in the RTPS port of this participant
  return locator;
}

eprosima::fastrtps::Duration_t MillisecondsDuration(int64_t ms) {
  return {static_cast<int32_t>(ms / 1000), static_cast<uint32_t>(ms % 1000) * 1'000'000U};
}

template <class Qos>
void ApplyTopic(Qos& qos, const TopicSpec& spec, History kind, int depth) {
  qos.history().kind =
      kind == History::kKeepAll ? dds::KEEP_ALL_HISTORY_QOS : dds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = depth;
  qos.resource_limits().max_instances = spec.max_instances;
  qos.resource_limits().max_samples_per_instance = depth;
  qos.resource_limits().max_samples = spec.max_instances * depth;
  qos.resource_limits().allocated_samples = depth;
  qos.reliability().kind = spec.reliability == Reliability::kReliable
                               ? dds::RELIABLE_RELIABILITY_QOS
                               : dds::BEST_EFFORT_RELIABILITY_QOS;
  qos.reliability().max_blocking_time = MillisecondsDuration(spec.max_blocking_time.count());
  qos.durability().kind = spec.durability == Durability::kTransientLocal
                              ? dds::TRANSIENT_LOCAL_DURABILITY_QOS
                              : dds::VOLATILE_DURABILITY_QOS;
  // Unbounded sequences: fastddsgen sizes them for 100 elements, so payloads must grow
  // (docs/transport.md §9).
  qos.endpoint().history_memory_policy = rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  qos.data_sharing().off();  // no /dev/shm files (see the header)
}

// SPDP multicast address and port of a domain (RTPS: 239.255.0.1, 7400 + 250 * domain).
rtps::Locator_t SpdpMulticastLocator(int domain) {
  return UdpLocator("239.255.0.1", static_cast<uint32_t>(7400 + 250 * domain));
}

// DDS-Security with Fast DDS's builtin plugins (docs/security.md): the files of config.security as
// participant properties.
void ApplySecurity(dds::DomainParticipantQos& qos, const SecurityConfig& security) {
  if (!security.enable) return;
  auto& props = qos.properties().properties();
  // Fast DDS takes "file://" and what follows as the path, so the path is made absolute here.
  const auto file = [](const std::string& path) {
    return "file://" + std::filesystem::absolute(path).string();
  };
  props.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
  props.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_ca", file(security.identity_ca));
  props.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_certificate",
                     file(security.certificate));
  props.emplace_back("dds.sec.auth.builtin.PKI-DH.private_key", file(security.private_key));
  props.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
  props.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions_ca",
                     file(security.permissions_ca));
  props.emplace_back("dds.sec.access.builtin.Access-Permissions.governance",
                     file(security.governance));
  props.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions",
                     file(security.permissions));
  props.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

}  // namespace

dds::DomainParticipantQos MakeParticipantQos(const TransportConfig& config) {
  dds::DomainParticipantQos qos = dds::PARTICIPANT_QOS_DEFAULT;
  qos.name(fmt::format("flam/{}/{}", config.run, getpid()));
  ApplySecurity(qos, config.security);

  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->sendBufferSize = static_cast<uint32_t>(config.socket_buffer_bytes);
  udp->receiveBufferSize = static_cast<uint32_t>(config.socket_buffer_bytes);
  udp->maxMessageSize = kMaxMessageSize;
  // Unicast discovery probes this many participant ports per peer (the default, 4, finds only the
  // first four processes of a host).
  udp->maxInitialPeersRange = static_cast<uint32_t>(config.max_participants_per_host);
  std::string local_ip = "0.0.0.0";
  if (!config.interface.empty()) {
    local_ip = ResolveInterface(config.interface).ipv4;
    udp->interfaceWhiteList.push_back(local_ip);
  }
  qos.transport().use_builtin_transports = false;  // shared memory only when asked for
  if (config.shared_memory) {
    // docs/transport.md §4: Fast DDS peers on this host exchange data through /dev/shm; discovery,
    // other hosts and Cyclone peers stay on UDP.
    auto shm = std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>();
    shm->segment_size(static_cast<uint32_t>(config.shared_memory_segment_mb) << 20);
    qos.transport().user_transports.push_back(shm);
  }
  qos.transport().user_transports.push_back(udp);
  qos.transport().send_socket_buffer_size = static_cast<uint32_t>(config.socket_buffer_bytes);
  qos.transport().listen_socket_buffer_size = static_cast<uint32_t>(config.socket_buffer_bytes);

  auto& builtin = qos.wire_protocol().builtin;
  // No XTypes type lookup; the types carry no TypeObject/TypeInformation (docs/transport.md §8).
  builtin.typelookup_config.use_client = false;
  builtin.typelookup_config.use_server = false;
  builtin.readerHistoryMemoryPolicy = rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  builtin.writerHistoryMemoryPolicy = rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  // Participant liveliness (TransportConfig::lease_ms): a killed peer is forgotten after the lease.
  builtin.discovery_config.leaseDuration = MillisecondsDuration(config.lease_ms);
  builtin.discovery_config.leaseDuration_announcementperiod =
      MillisecondsDuration(config.announce_ms);

  if (!config.discovery_server.empty()) {
    const ServerAddress server =
        ParseServerAddress("transport.discovery_server", config.discovery_server);
    eprosima::fastdds::rtps::RemoteServerAttributes remote;
    if (!remote.ReadguidPrefix(kDiscoveryServerPrefix)) {
      throw TransportError("Fast DDS rejected the discovery server GUID prefix");
    }
    remote.metatrafficUnicastLocatorList.push_back(UdpLocator(server.ip, server.port));
    builtin.discovery_config.discoveryProtocol = rtps::DiscoveryProtocol_t::CLIENT;
    builtin.discovery_config.m_DiscoveryServers.push_back(remote);
    // A server on this host answers the clients of this host through 127.0.0.1: Fast DDS sends to
    // a local address over loopback when its own transport allows it, and fast-discovery-server's
    // whitelists nothing. A client bound to another interface alone never hears it (measured on a
    // veth pair between network namespaces, tests/system/two_hosts_test.cc), so it listens on
    // loopback too; what it announces stays the interface's address.
    const bool server_here = std::ranges::any_of(
        ListInterfaces(), [&](const HostInterface& i) { return i.ipv4 == server.ip; });
    if (server_here && !udp->interfaceWhiteList.empty() && local_ip != "127.0.0.1") {
      udp->interfaceWhiteList.push_back("127.0.0.1");
    }
  }

  if (!config.multicast) {
    // Unicast only: listen on this participant's unicast ports, announce to the peers.
    builtin.metatrafficMulticastLocatorList.clear();
    builtin.metatrafficUnicastLocatorList.clear();
    builtin.metatrafficUnicastLocatorList.push_back(UdpLocator(local_ip, 0));
    qos.wire_protocol().default_unicast_locator_list.clear();
    // With shared memory the data locators are left to the transports: Fast DDS then announces
    // one per transport, the shared-memory one and the UDP one of the whitelisted interface.
    if (!config.shared_memory) {
      qos.wire_protocol().default_unicast_locator_list.push_back(UdpLocator(local_ip, 0));
    }
    qos.wire_protocol().default_multicast_locator_list.clear();
  }
  if (config.discovery_server.empty()) {
    // Initial peers replace Fast DDS's default announcement target (the SPDP multicast group), so
    // with multicast on and explicit peers the group is listed too.
    builtin.initialPeersList.clear();
    for (const auto& peer : config.peers) builtin.initialPeersList.push_back(UdpLocator(peer, 0));
    if (config.multicast && !config.peers.empty()) {
      builtin.initialPeersList.push_back(SpdpMulticastLocator(config.domain));
    }
  }
  return qos;
}

dds::DataWriterQos MakeDataWriterQos(const TopicSpec& spec, const TransportConfig& config) {
  dds::DataWriterQos qos = dds::DATAWRITER_QOS_DEFAULT;
  ApplyTopic(qos, spec, spec.writer_history, spec.writer_depth);
  qos.reliable_writer_qos().times.heartbeatPeriod = MillisecondsDuration(config.heartbeat_ms);
  qos.publish_mode().kind = dds::SYNCHRONOUS_PUBLISH_MODE;
  qos.reliable_writer_qos().disable_heartbeat_piggyback = !config.heartbeat_piggyback;
  qos.reliable_writer_qos().times.nackSupressionDuration = MillisecondsDuration(kNackSuppressionMs);
  return qos;
}

dds::DataReaderQos MakeDataReaderQos(const TopicSpec& spec) {
  dds::DataReaderQos qos = dds::DATAREADER_QOS_DEFAULT;
  ApplyTopic(qos, spec, spec.reader_history, spec.reader_depth);
  // Acknowledge at once: Fast DDS's 5 ms wait after each heartbeat held a Cyclone writer, whose
  // window adapts to how fast it is acknowledged, to ~3,600 segments/s (10,000 without the wait;
  // docs/transport.md).
  qos.reliable_reader_qos().times.heartbeatResponseDelay = MillisecondsDuration(0);
  return qos;
}

}  // namespace flam::transport::fastdds
