// Deterministic samples of every message type for the transport tests and their peer process: both
// sides build the same sample from the same arguments, so the reader can check field by field.
#pragma once

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>

#include <cstdint>
#include <string>
#include <vector>

#include "idl/messages.h"
#include "transport/transport.h"

namespace flam::transport::testing {

// Dimensions of a full-length segment: l_s = 145 steps of the h1 task with a 210-float observation;
// 37,648 floats, ~150 KB like the segments of docs/transport.md §9.
inline constexpr uint32_t kSegmentSteps = 145;
inline constexpr uint32_t kSegmentObsDim = 210;
inline constexpr uint32_t kSegmentActionDim = 19;

// 20 MB of weights: 5M float32 (the 20,000,016 B sample of docs/transport.md §9).
inline constexpr size_t kLargeWeightFloats = 5'000'000;

// Valid samples (they pass Validate as built; Writer::Write then stamps seq and send time).
// A segment whose every value derives from (actor_id, segment_index).
msg::TrajectorySegment MakeSegment(uint32_t actor_id, uint32_t segment_index,
                                   uint32_t n_steps = kSegmentSteps,
                                   uint32_t obs_dim = kSegmentObsDim,
                                   uint32_t action_dim = kSegmentActionDim);
msg::LabelledSegment MakeLabelled(uint32_t actor_id, uint32_t segment_index, uint32_t n_steps = 4,
                                  uint32_t obs_dim = 6, uint32_t action_dim = 3);
// Weights `version` with `n_floats` values split into two tensors.
msg::PolicyWeights MakeWeights(uint32_t version, size_t n_floats);
msg::ProcessStatus MakeStatus(uint32_t process_id);

// The value MakeSegment puts at obs[i] (a cheap integrity check for large samples).
float SegmentObsValue(uint32_t actor_id, uint32_t segment_index, size_t i);
float WeightValue(uint32_t version, size_t i);

// Loopback config for tests: a domain of the tests' own (below the ephemeral port range) and a run
// name unique to `test_name` and this process tree. `dds` is a vendor name, or "fastdds+shm" for
// Fast DDS with transport.shared_memory on.
TransportConfig TestConfig(std::string_view dds, std::string_view run);
std::string UniqueRunName(std::string_view test_name);
// Applies "transport.key=value" (or "key=value") overrides to `config`, as a process's --set does.
void ApplyTransportOverrides(TransportConfig& config, const std::vector<std::string>& sets);
inline constexpr int kTestDomain = 91;

// `in` as XCDR1 with its encapsulation header, as a reader receives it (the wire format both
// vendors share).
template <class T>
std::vector<char> SerializeCdr(const T& in) {
  std::vector<char> bytes(T::getCdrSerializedSize(in) + 4);
  eprosima::fastcdr::FastBuffer buffer(bytes.data(), bytes.size());
  eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN,
                             eprosima::fastcdr::Cdr::DDS_CDR);
  cdr.serialize_encapsulation();
  in.serialize(cdr);
  bytes.resize(cdr.getSerializedDataLength());
  return bytes;
}

}  // namespace flam::transport::testing
