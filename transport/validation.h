// Validation of received samples at the transport boundary, and per-reason rejection counts.
// A sample that fails is dropped, counted under its reason and logged once per (topic, reason).
// Consumers count their own application-level rejections (unknown task, wrong weight shape,
// duplicates) with the same RejectionCounter so that every rejection shows up in one place.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "common/config.h"
#include "common/id_set.h"
#include "idl/messages.h"

namespace flam::transport {

enum class RejectReason : int {
  kFormatVersion = 0,  // header.format_version != kFormatVersion
  kSizeMismatch,       // sequence lengths do not match the size fields, or sizes out of bounds
  kNonFinite,          // NaN/Inf where the schema forbids it
  kOutOfRange,         // a value outside its documented range (actions outside [-1, 1], ...)
  kBadField,           // empty task id, unknown role, malformed model spec, ...
  kUnknownTask,        // application: task id this process does not serve
  kWrongShape,         // application: weights that do not fit the model
  kDuplicate,          // application: a segment already ingested
  kForeignWriter,      // application: a writer that is not a member of the run (weights from
                       // another learner id)
  kInconsistent,       // fields that contradict each other (a labelled R that is not Eq. 7 of
                       // the sample's own R_T, R_S, lambda, q and l_e)
  kCount
};

// Stable snake_case name used in logs, metrics and flam-top ("size_mismatch").
std::string_view ReasonName(RejectReason reason);

struct RejectionCounts {
  std::array<uint64_t, static_cast<size_t>(RejectReason::kCount)> by_reason{};
  uint64_t Total() const;
  uint64_t operator[](RejectReason r) const { return by_reason[static_cast<size_t>(r)]; }
};

// Thread-safe counters (atomics); logging happens once per (topic, reason) per process.
class RejectionCounter {
 public:
  explicit RejectionCounter(std::string topic = "") : topic_(std::move(topic)) {}
  void Count(RejectReason reason, std::string_view detail);
  RejectionCounts Snapshot() const;

 private:
  std::string topic_;
  std::array<std::atomic<uint64_t>, static_cast<size_t>(RejectReason::kCount)> counts_{};
};

struct Rejection {
  RejectReason reason;
  std::string detail;  // names the field and the offending values
};

// What a sample may hold beyond its schema: bounds on magnitudes (config section
// transport.limits; the defaults are orders of magnitude above any real value, so that only a
// forged sample meets them) and l_s. A finite but huge observation would otherwise reach the
// learner's networks; a segment longer than l_s is not one an actor of this run cut.
struct SampleLimits {
  double max_abs_obs = 1e6;     // observations and robot poses (real H1 values stay below 1e3)
  double max_abs_reward = 1e6;  // R_T, R_S and R per step (Humanoid-Bench rewards are <= ~10)
  double max_abs_weight = 1e6;  // every weight of PolicyWeights
  // l_s, the run's run.segment_steps: each process copies it here before it creates its
  // participant (not a key of this section, so that l_s has one owner).
  uint32_t segment_steps = msg::kMaxSegmentSteps;

  template <class V>
  void Visit(V& v) {
    v.Field("max_abs_obs", max_abs_obs,
            "largest |value| accepted in an observation or robot pose; larger samples are "
            "rejected (out_of_range)",
            common::Range<double>{1, 1e30});
    v.Field("max_abs_reward", max_abs_reward,
            "largest |value| accepted in a task, stabilizing or training reward",
            common::Range<double>{1, 1e30});
    v.Field("max_abs_weight", max_abs_weight, "largest |value| accepted in published weights",
            common::Range<double>{1, 1e30});
  }
};

// Each returns the first problem found, or nullopt when the sample is well-formed and within
// `limits`.
std::optional<Rejection> Validate(const msg::TrajectorySegment& sample,
                                  const SampleLimits& limits = {});
std::optional<Rejection> Validate(const msg::LabelledSegment& sample,
                                  const SampleLimits& limits = {});
std::optional<Rejection> Validate(const msg::PolicyWeights& sample,
                                  const SampleLimits& limits = {});
std::optional<Rejection> Validate(const msg::ProcessStatus& sample,
                                  const SampleLimits& limits = {});

// Admission of a segment's writer: nullopt when the run's admitted actor ids (`admitted`, parsed
// from run.actor_ids = `actor_ids`) hold `actor_id`, else foreign_writer. Every segment reader
// (reward service, learner) asks this before anything else.
std::optional<Rejection> CheckAdmitted(uint32_t actor_id, const common::IdSet& admitted,
                                       std::string_view actor_ids);

}  // namespace flam::transport
