#include "transport/cyclone/config_xml.h"

#include <fmt/format.h>

#include <algorithm>

#include "transport/host_network.h"

namespace flam::transport::cyclone {
namespace {

std::string BufferSizeElement(const char* name, int requested, std::optional<int64_t> cap) {
  const int64_t min = cap ? std::min<int64_t>(requested, *cap) : requested;
  return fmt::format("<{0} min=\"{1}B\" max=\"{2}B\"/>", name, min, requested);
}

}  // namespace

std::string MakeConfigXml(const TransportConfig& config, const ConfigXmlOptions& options) {
  std::string nic;
  if (config.interface.empty()) {
    nic = "<NetworkInterface autodetermine=\"true\"/>";
  } else {
    // Resolved and therefore a plain name from this host's interface list (safe inside XML).
    nic = fmt::format("<NetworkInterface name=\"{}\"/>", ResolveInterface(config.interface).name);
  }
  std::string peers;
  for (const auto& peer : config.peers) {  // validated IPv4 addresses
    peers += fmt::format("<Peer address=\"{}\"/>", peer);
  }
  std::string tracing;
  if (!options.trace_file.empty()) {
    if (options.trace_file.find_first_of("<>&\"'") != std::string::npos) {
      throw TransportError(fmt::format(
          "Cyclone trace file '{}': the path must not contain < > & \" or '", options.trace_file));
    }
    tracing = fmt::format(
        "<Tracing><Category>${{FLAM_CYCLONE_TRACE_CATEGORIES:-config}}</Category><OutputFile>{}</"
        "OutputFile></Tracing>",
        options.trace_file);
  }
  return fmt::format(
      "<CycloneDDS><Domain id=\"any\">"
      "<General>"
      "<Interfaces>{nic}</Interfaces>"
      "<AllowMulticast>{multicast}</AllowMulticast>"
      "<MaxMessageSize>{max_message}</MaxMessageSize>"
      "<FragmentSize>{fragment}</FragmentSize>"
      "</General>"
      "<Discovery>"
      "<ParticipantIndex>auto</ParticipantIndex>"
      "<MaxAutoParticipantIndex>{max_index}</MaxAutoParticipantIndex>"
      "<Peers>{peers}</Peers>"
      "<LeaseDuration>{lease_ms}ms</LeaseDuration>"
      "<SPDPInterval>{announce_ms}ms</SPDPInterval>"
      "</Discovery>"
      "<Internal>"
      "{rcvbuf}{sndbuf}"
      "<Watermarks><WhcHigh>{whc_high}</WhcHigh></Watermarks>"
      "</Internal>"
      "{tracing}"
      "</Domain></CycloneDDS>",
      fmt::arg("nic", nic), fmt::arg("multicast", config.multicast ? "true" : "false"),
      fmt::arg("max_message", kMaxMessageSize), fmt::arg("fragment", kFragmentSize),
      fmt::arg("max_index", config.max_participants_per_host - 1), fmt::arg("peers", peers),
      fmt::arg("lease_ms", config.lease_ms), fmt::arg("announce_ms", config.announce_ms),
      fmt::arg("rcvbuf", BufferSizeElement("SocketReceiveBufferSize", config.socket_buffer_bytes,
                                           options.rmem_max)),
      fmt::arg("sndbuf", BufferSizeElement("SocketSendBufferSize", config.socket_buffer_bytes,
                                           options.wmem_max)),
      fmt::arg("whc_high", kWhcHigh), fmt::arg("tracing", tracing));
}

}  // namespace flam::transport::cyclone
