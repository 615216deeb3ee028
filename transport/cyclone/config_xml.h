// The Cyclone DDS domain configuration for a TransportConfig, as the XML text that
// dds_create_domain takes (the CYCLONEDDS_URI format). Kept apart from the backend so that tests
// can check it, and have Cyclone trace the effective values, without a full participant.
#pragma once

#include <optional>
#include <string>

#include "transport/transport.h"

namespace flam::transport::cyclone {

// Large-sample tuning (docs/transport.md §9): 64 KB datagrams, 63 KiB fragments (Cyclone's
// defaults, 14,720 B and 1,344 B, make a 20 MB sample ~15,000 fragments).
inline constexpr const char* kMaxMessageSize = "65500B";
inline constexpr const char* kFragmentSize = "63KiB";
// Unacknowledged bytes per writer before write() blocks; above one 20 MB weights sample and
// ~400 segments of 150 KB.
inline constexpr const char* kWhcHigh = "64MiB";

struct ConfigXmlOptions {
  // net.core.rmem_max/wmem_max: the socket buffer minimum Cyclone insists on is capped there, since
  // Cyclone fails to start when it cannot get its minimum (the maximum stays the request).
  std::optional<int64_t> rmem_max;
  std::optional<int64_t> wmem_max;
  // When set, Cyclone writes its effective configuration to this file (Tracing category "config").
  std::string trace_file;
};

std::string MakeConfigXml(const TransportConfig& config, const ConfigXmlOptions& options);

}  // namespace flam::transport::cyclone
