// What the transport needs to know about this host's network: interface lookup, address parsing,
// the kernel's socket buffer caps, and the checks a TransportConfig must pass before a participant
// is created. Vendor-neutral; both backends use it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "transport/transport.h"

namespace flam::transport {

struct HostInterface {
  std::string name;  // e.g. "lo"
  std::string ipv4;  // dotted quad, e.g. "127.0.0.1"
  bool loopback = false;
  bool multicast = false;  // the interface has the MULTICAST flag
};

// Finds the IPv4 interface named `name_or_address` (an interface name or one of its addresses).
// Throws TransportError listing this host's IPv4 interfaces when there is none.
HostInterface ResolveInterface(std::string_view name_or_address);

// Every up interface with an IPv4 address.
std::vector<HostInterface> ListInterfaces();

// True for a dotted-quad IPv4 address ("10.0.0.1").
bool IsIpv4Address(std::string_view text);

struct ServerAddress {
  std::string ip;
  uint16_t port = 0;
};
// Parses "ip:port" (IPv4, port 1..65535); throws TransportError naming `key` otherwise.
ServerAddress ParseServerAddress(std::string_view key, std::string_view text);

// The highest UDP port a participant of `config` may use under the RTPS port mapping (7400 + 250 *
// domain + 11 + 2 * participant index, docs/transport.md §8); both vendors use that mapping.
int HighestRtpsPort(const TransportConfig& config);

// True for a valid run name: 1 to 64 characters of [A-Za-z0-9_.-] (it becomes the DDS partition
// and names it in DDS-Security permissions, so it must hold no wildcard).
bool IsRunName(std::string_view run);

// Checks what the config's Visit cannot: run name characters (a partition name must not contain
// wildcards), peer and server addresses, the port range, vendor-specific options. Throws
// TransportError naming the key, the value and what is allowed.
void ValidateTransportConfig(const TransportConfig& config);

// net.core.rmem_max / wmem_max in bytes, or nullopt where /proc/sys is not readable.
std::optional<int64_t> ReadRmemMax();
std::optional<int64_t> ReadWmemMax();

// Warns (once per process) when the kernel caps socket buffers below `requested_bytes`: requests
// above net.core.rmem_max/wmem_max are clamped silently and large samples then lose datagrams.
void WarnIfSocketBuffersCapped(int requested_bytes);

}  // namespace flam::transport
