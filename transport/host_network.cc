#include "transport/host_network.h"

#include <arpa/inet.h>
#include <fmt/format.h>
#include <ifaddrs.h>
#include <net/if.h>
#include <netinet/in.h>

#include <algorithm>
#include <charconv>
#include <fstream>

#include "common/log.h"

namespace flam::transport {
namespace {

// RTPS well-known port mapping (DDSI-RTPS 2.x §9.6.1.1), used by both vendors by default.
constexpr int kPortBase = 7400;
constexpr int kDomainGain = 250;
constexpr int kParticipantGain = 2;
constexpr int kUserUnicastOffset = 11;

std::optional<int64_t> ReadProcInt(const char* path) {
  std::ifstream in(path);
  int64_t value = 0;
  if (!(in >> value)) return std::nullopt;
  return value;
}

bool IsRunNameChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '-' || c == '.';
}

std::string InterfaceList() {
  std::string list;
  for (const auto& i : ListInterfaces()) {
    list += fmt::format("{}{} ({})", list.empty() ? "" : ", ", i.name, i.ipv4);
  }
  return list.empty() ? "none" : list;
}

}  // namespace

bool IsRunName(std::string_view run) {
  return !run.empty() && run.size() <= 64 && std::all_of(run.begin(), run.end(), IsRunNameChar);
}

std::vector<HostInterface> ListInterfaces() {
  std::vector<HostInterface> result;
  ifaddrs* addrs = nullptr;
  if (getifaddrs(&addrs) != 0) return result;
  for (ifaddrs* a = addrs; a != nullptr; a = a->ifa_next) {
    if (a->ifa_addr == nullptr || a->ifa_addr->sa_family != AF_INET) continue;
    if ((a->ifa_flags & IFF_UP) == 0) continue;
    char text[INET_ADDRSTRLEN] = {};
    const auto* sin = reinterpret_cast<const sockaddr_in*>(a->ifa_addr);
    if (inet_ntop(AF_INET, &sin->sin_addr, text, sizeof text) == nullptr) continue;
    result.push_back({a->ifa_name, text, (a->ifa_flags & IFF_LOOPBACK) != 0,
                      (a->ifa_flags & IFF_MULTICAST) != 0});
  }
  freeifaddrs(addrs);
  return result;
}

HostInterface ResolveInterface(std::string_view name_or_address) {
  for (const auto& i : ListInterfaces()) {
    if (i.name == name_or_address || i.ipv4 == name_or_address) return i;
  }
  throw TransportError(
      fmt::format("transport.interface '{}': no such IPv4 interface on this host; available are {}",
                  name_or_address, InterfaceList()));
}

bool IsIpv4Address(std::string_view text) {
  in_addr addr{};
  return inet_pton(AF_INET, std::string(text).c_str(), &addr) == 1;
}

ServerAddress ParseServerAddress(std::string_view key, std::string_view text) {
  const size_t colon = text.rfind(':');
  const auto fail = [&] {
    return TransportError(
        fmt::format("{} '{}': expected ip:port with an IPv4 address and a port in "
                    "[1, 65535], e.g. 10.200.0.1:11811",
                    key, text));
  };
  if (colon == std::string_view::npos) throw fail();
  ServerAddress server;
  server.ip = std::string(text.substr(0, colon));
  const std::string_view port_text = text.substr(colon + 1);
  int port = 0;
  const auto [end, ec] =
      std::from_chars(port_text.data(), port_text.data() + port_text.size(), port);
  if (ec != std::errc() || end != port_text.data() + port_text.size() || port < 1 || port > 65535 ||
      !IsIpv4Address(server.ip)) {
    throw fail();
  }
  server.port = static_cast<uint16_t>(port);
  return server;
}

int HighestRtpsPort(const TransportConfig& config) {
  return kPortBase + kDomainGain * config.domain + kUserUnicastOffset +
         kParticipantGain * (config.max_participants_per_host - 1);
}

void ValidateTransportConfig(const TransportConfig& config) {
  const Vendor vendor = ParseVendor(config.dds);
  if (!IsRunName(config.run)) {
    throw TransportError(fmt::format(
        "transport.run '{}': a run name is 1 to 64 characters of [A-Za-z0-9_.-] (it becomes the "
        "DDS partition; wildcards would match other runs)",
        config.run));
  }
  for (const auto& peer : config.peers) {
    if (!IsIpv4Address(peer)) {
      throw TransportError(
          fmt::format("transport.peers: '{}' is not an IPv4 address (e.g. 10.200.0.2)", peer));
    }
  }
  if (!config.multicast && config.peers.empty() && config.discovery_server.empty()) {
    throw TransportError(
        "transport: multicast is off and peers is empty, so no participant could ever be "
        "discovered; set transport.peers (e.g. [127.0.0.1]), transport.multicast=true or "
        "transport.discovery_server");
  }
  if (config.announce_ms >= config.lease_ms) {
    throw TransportError(fmt::format(
        "transport.announce_ms {} must be below transport.lease_ms {} (peers would drop this "
        "process between two announcements)",
        config.announce_ms, config.lease_ms));
  }
  CheckSecurityFiles(config.security);
  if (!config.discovery_server.empty()) {
    if (config.security.enable) {
      throw TransportError(
          "transport.discovery_server with transport.security.enable: a discovery server takes no "
          "part in DDS-Security here; with security use transport.peers or multicast");
    }
    if (vendor != Vendor::kFastDds) {
      throw TransportError(fmt::format(
          "transport.discovery_server '{}': a discovery server is Fast DDS only; with dds=cyclone "
          "use transport.peers",
          config.discovery_server));
    }
    ParseServerAddress("transport.discovery_server", config.discovery_server);
  }
  if (HighestRtpsPort(config) > 65535) {
    throw TransportError(fmt::format(
        "transport.domain {} with max_participants_per_host {} needs UDP ports up to {} (> 65535); "
        "use a smaller domain id",
        config.domain, config.max_participants_per_host, HighestRtpsPort(config)));
  }
  if (!config.interface.empty()) {
    const HostInterface nic = ResolveInterface(config.interface);
    if (config.multicast && !nic.multicast) {
      throw TransportError(fmt::format(
          "transport.multicast is on but interface {} ({}) has no MULTICAST flag; use peers "
          "(transport.multicast=false) or enable multicast on it (ip link set {} multicast on)",
          nic.name, nic.ipv4, nic.name));
    }
  }
}

std::optional<int64_t> ReadRmemMax() { return ReadProcInt("/proc/sys/net/core/rmem_max"); }
std::optional<int64_t> ReadWmemMax() { return ReadProcInt("/proc/sys/net/core/wmem_max"); }

void WarnIfSocketBuffersCapped(int requested_bytes) {
  const auto check = [&](const char* name, std::optional<int64_t> cap) {
    if (cap && *cap < requested_bytes) {
      common::WarnOnce(
          fmt::format("transport.{}", name),
          fmt::format("net.core.{} is {} B, below the {} B socket buffers the transport requests; "
                      "the kernel clamps the request silently and large samples will lose "
                      "datagrams (raise it: sysctl -w net.core.{}={})",
                      name, *cap, requested_bytes, name, requested_bytes));
    }
  };
  check("rmem_max", ReadRmemMax());
  check("wmem_max", ReadWmemMax());
}

}  // namespace flam::transport
