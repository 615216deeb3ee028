#include "transport/validation.h"

#include <fmt/format.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>
#include <span>

#include "common/flam_reward.h"
#include "common/log.h"

namespace flam::transport {
namespace {

constexpr std::array<std::string_view, static_cast<size_t>(RejectReason::kCount)> kReasonNames = {
    "format_version", "size_mismatch", "non_finite", "out_of_range",   "bad_field",
    "unknown_task",   "wrong_shape",   "duplicate",  "foreign_writer", "inconsistent",
};

Rejection Reject(RejectReason reason, std::string detail) { return {reason, std::move(detail)}; }

// True when every value is finite. Tests the exponent bits so that the loop vectorizes
// (std::isfinite does not under the default floating-point model); 5M weights take ~2 ms.
bool AllFinite(std::span<const float> values) {
  constexpr uint32_t kExponent = 0x7f800000u;
  uint32_t all_exponent = 0;
  for (float v : values) {
    uint32_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    all_exponent |= static_cast<uint32_t>((bits & kExponent) == kExponent);
  }
  return all_exponent == 0;
}

// Index of the first non-finite value (for the message; only called once a check failed).
size_t FirstNonFinite(std::span<const float> values) {
  for (size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) return i;
  }
  return values.size();
}

std::optional<Rejection> CheckFinite(std::string_view field, std::span<const float> values) {
  if (AllFinite(values)) return std::nullopt;
  const size_t i = FirstNonFinite(values);
  return Reject(RejectReason::kNonFinite,
                fmt::format("{}[{}] is {} (must be finite)", field, i, values[i]));
}

std::optional<Rejection> CheckFinite(std::string_view field, float value) {
  if (std::isfinite(value)) return std::nullopt;
  return Reject(RejectReason::kNonFinite, fmt::format("{} is {} (must be finite)", field, value));
}

// True when every |v| <= limit (and so finite). Compares the bit patterns of |v| as integers, which
// order like the values for non-negative floats and put Inf and NaN above every finite value, so
// that the loop vectorizes: as signed integers (both are below 2^31, and SIMD compares those in one
// instruction), into a block of independent accumulators (one would chain every vector operation
// to the one before), in an AVX2 copy chosen at load time where the CPU has it. Validating a
// 150 KB segment took 11.3 us with a finiteness pass and a bound pass per array, one unsigned
// accumulator each; 1.9 us now (docs/transport.md §1).
__attribute__((target_clones("avx2", "default"))) bool AllWithin(std::span<const float> values,
                                                                 double limit) {
  float bound = static_cast<float>(std::min(limit, static_cast<double>(FLT_MAX)));
  if (static_cast<double>(bound) > limit) bound = std::nextafter(bound, 0.0f);
  int32_t bound_bits;
  std::memcpy(&bound_bits, &bound, sizeof bound_bits);
  const auto beyond = [bound_bits](float v) {
    int32_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    return static_cast<int32_t>((bits & 0x7fffffff) > bound_bits);
  };
  constexpr size_t kBlock = 64;
  std::array<int32_t, kBlock> any_in_lane{};
  size_t i = 0;
  for (; i + kBlock <= values.size(); i += kBlock) {
    for (size_t j = 0; j < kBlock; ++j) any_in_lane[j] |= beyond(values[i + j]);
  }
  int32_t any = 0;
  for (; i < values.size(); ++i) any |= beyond(values[i]);
  for (int32_t lane : any_in_lane) any |= lane;
  return any == 0;
}

// Every value finite and |v| <= limit, in one pass: the usual case of CheckFinite followed by
// CheckMagnitude, which then need not run.
bool Within(std::span<const float> values, double limit) {
  return limit >= 0 && AllWithin(values, limit);
}

// Runs after CheckFinite: every value is finite.
std::optional<Rejection> CheckMagnitude(std::string_view field, std::span<const float> values,
                                        double limit, std::string_view key) {
  if (limit >= 0 && AllWithin(values, limit)) return std::nullopt;
  float largest = 0;
  for (float v : values) largest = std::max(largest, std::fabs(v));
  if (largest <= limit) return std::nullopt;
  size_t i = 0;
  while (std::fabs(values[i]) != largest) ++i;
  return Reject(RejectReason::kOutOfRange,
                fmt::format("{}[{}] is {:g}, beyond transport.limits.{} = {:g}", field, i,
                            values[i], key, limit));
}

std::optional<Rejection> CheckLength(std::string_view field, size_t actual, uint64_t expected,
                                     std::string_view formula) {
  if (actual == expected) return std::nullopt;
  return Reject(RejectReason::kSizeMismatch, fmt::format("{} has {} values, expected {} ({})",
                                                         field, actual, expected, formula));
}

std::optional<Rejection> CheckBound(std::string_view field, uint64_t value, uint64_t lo,
                                    uint64_t hi) {
  if (value >= lo && value <= hi) return std::nullopt;
  return Reject(RejectReason::kSizeMismatch,
                fmt::format("{} is {}, allowed is [{}, {}]", field, value, lo, hi));
}

std::optional<Rejection> CheckActions(std::span<const float> action) {
  for (size_t i = 0; i < action.size(); ++i) {
    if (action[i] < -1.0f || action[i] > 1.0f) {
      return Reject(RejectReason::kOutOfRange,
                    fmt::format("action[{}] is {} (allowed is [-1, 1])", i, action[i]));
    }
  }
  return std::nullopt;
}

std::optional<Rejection> CheckHeader(const msg::SampleHeader& header, bool needs_task) {
  if (header.format_version() != msg::kFormatVersion) {
    return Reject(RejectReason::kFormatVersion,
                  fmt::format("header.format_version is {}, this process reads version {}",
                              header.format_version(), msg::kFormatVersion));
  }
  if (needs_task && header.task_id().size() == 0) {
    return Reject(RejectReason::kBadField, "header.task_id is empty");
  }
  return std::nullopt;
}

std::optional<Rejection> CheckEpisodeEnd(bool last_in_episode, bool terminated, bool truncated) {
  if ((terminated || truncated) && !last_in_episode) {
    return Reject(RejectReason::kBadField,
                  "terminated or truncated is set but last_in_episode is not");
  }
  return std::nullopt;
}

// Shared by TrajectorySegment and LabelledSegment: the step, observation and action dimensions.
std::optional<Rejection> CheckStepDims(uint32_t n_steps, uint32_t obs_dim, uint32_t action_dim,
                                       const SampleLimits& limits) {
  const uint32_t max_steps = std::min(limits.segment_steps, msg::kMaxSegmentSteps);
  if (n_steps > max_steps && n_steps <= msg::kMaxSegmentSteps) {
    return Reject(RejectReason::kSizeMismatch,
                  fmt::format("n_steps is {}, but this run's segments have at most {} "
                              "(run.segment_steps, l_s)",
                              n_steps, max_steps));
  }
  if (auto r = CheckBound("n_steps", n_steps, 1, max_steps)) return r;
  if (auto r = CheckBound("obs_dim", obs_dim, 1, msg::kMaxObsDim)) return r;
  if (auto r = CheckBound("action_dim", action_dim, 1, msg::kMaxActionDim)) return r;
  return std::nullopt;
}

template <class Seq>
std::span<const float> Span(const Seq& seq) {
  return {seq.data(), seq.size()};
}

// What segments and labelled segments share: the transitions o_t, a_t, R_T(t) of one episode piece.
template <class S>
std::optional<Rejection> CheckTransitions(const S& s, const SampleLimits& limits) {
  if (auto r = CheckStepDims(s.n_steps(), s.obs_dim(), s.action_dim(), limits)) return r;
  const uint64_t n = s.n_steps();
  if (auto r = CheckLength("obs", s.obs().size(), (n + 1) * s.obs_dim(), "(n_steps + 1) x obs_dim"))
    return r;
  if (auto r = CheckLength("action", s.action().size(), n * s.action_dim(), "n_steps x action_dim"))
    return r;
  if (auto r = CheckLength("task_reward", s.task_reward().size(), n, "n_steps")) return r;
  // One pass per array in the usual case; a sample that fails it is checked field by field, so
  // that the rejection names the first fault in this order.
  if (!(Within(Span(s.obs()), limits.max_abs_obs) && Within(Span(s.action()), 1.0) &&
        Within(Span(s.task_reward()), limits.max_abs_reward))) {
    if (auto r = CheckFinite("obs", Span(s.obs()))) return r;
    if (auto r = CheckFinite("action", Span(s.action()))) return r;
    if (auto r = CheckFinite("task_reward", Span(s.task_reward()))) return r;
    if (auto r = CheckActions(Span(s.action()))) return r;
    if (auto r = CheckMagnitude("obs", Span(s.obs()), limits.max_abs_obs, "max_abs_obs")) return r;
    if (auto r = CheckMagnitude("task_reward", Span(s.task_reward()), limits.max_abs_reward,
                                "max_abs_reward"))
      return r;
  }
  return CheckEpisodeEnd(s.last_in_episode(), s.terminated(), s.truncated());
}

}  // namespace

std::string_view ReasonName(RejectReason reason) {
  const auto i = static_cast<size_t>(reason);
  return i < kReasonNames.size() ? kReasonNames[i] : "unknown";
}

uint64_t RejectionCounts::Total() const {
  uint64_t total = 0;
  for (uint64_t n : by_reason) total += n;
  return total;
}

void RejectionCounter::Count(RejectReason reason, std::string_view detail) {
  const auto i = static_cast<size_t>(reason);
  if (i >= counts_.size()) return;
  counts_[i].fetch_add(1, std::memory_order_relaxed);
  const std::string_view topic = topic_.empty() ? std::string_view("(no topic)") : topic_;
  common::WarnOnce(fmt::format("transport.reject.{}.{}", topic, ReasonName(reason)),
                   fmt::format("{}: rejected a sample ({}): {}; further rejections of this kind "
                               "are only counted",
                               topic, ReasonName(reason), detail));
}

RejectionCounts RejectionCounter::Snapshot() const {
  RejectionCounts snapshot;
  for (size_t i = 0; i < counts_.size(); ++i) {
    snapshot.by_reason[i] = counts_[i].load(std::memory_order_relaxed);
  }
  return snapshot;
}

std::optional<Rejection> Validate(const msg::TrajectorySegment& s, const SampleLimits& limits) {
  if (auto r = CheckHeader(s.header(), /*needs_task=*/true)) return r;
  if (auto r = CheckTransitions(s, limits)) return r;
  if (s.pose_dim() != msg::kRobotPoseDim) {
    return Reject(RejectReason::kSizeMismatch,
                  fmt::format("pose_dim is {}, the pose layout has {} (idl/robot_pose.h)",
                              s.pose_dim(), msg::kRobotPoseDim));
  }
  if (auto r = CheckLength("pose", s.pose().size(), (uint64_t{s.n_steps()} + 1) * s.pose_dim(),
                           "(n_steps + 1) x pose_dim"))
    return r;
  if (Within(Span(s.pose()), limits.max_abs_obs)) return std::nullopt;
  if (auto r = CheckFinite("pose", Span(s.pose()))) return r;
  return CheckMagnitude("pose", Span(s.pose()), limits.max_abs_obs, "max_abs_obs");
}

std::optional<Rejection> Validate(const msg::LabelledSegment& s, const SampleLimits& limits) {
  if (auto r = CheckHeader(s.header(), /*needs_task=*/true)) return r;
  if (auto r = CheckTransitions(s, limits)) return r;
  const uint64_t n = s.n_steps();
  if (auto r = CheckLength("stab_reward", s.stab_reward().size(), n, "n_steps")) return r;
  if (auto r = CheckLength("reward", s.reward().size(), n, "n_steps")) return r;
  if (auto r = CheckLength("similar_joints", s.similar_joints().size(), n, "n_steps")) return r;
  // As in CheckTransitions: the field-by-field checks of the two arrays only when a pass fails.
  const bool arrays_within = Within(Span(s.stab_reward()), limits.max_abs_reward) &&
                             Within(Span(s.reward()), limits.max_abs_reward);
  if (!arrays_within) {
    if (auto r = CheckFinite("stab_reward", Span(s.stab_reward()))) return r;
    if (auto r = CheckFinite("reward", Span(s.reward()))) return r;
  }
  if (auto r = CheckFinite("lambda", s.lambda())) return r;
  if (auto r = CheckFinite("expected_return", s.expected_return())) return r;
  if (auto r = CheckFinite("max_episode_length", s.max_episode_length())) return r;
  if (!(s.max_episode_length() > 0.0f)) {
    return Reject(RejectReason::kOutOfRange,
                  fmt::format("max_episode_length is {} (Eq. 7 divides by it; must be > 0)",
                              s.max_episode_length()));
  }
  if (s.prior_version().size() == 0) {
    return Reject(RejectReason::kBadField, "prior_version is empty");
  }
  if (!arrays_within) {
    if (auto r = CheckMagnitude("stab_reward", Span(s.stab_reward()), limits.max_abs_reward,
                                "max_abs_reward"))
      return r;
    if (auto r =
            CheckMagnitude("reward", Span(s.reward()), limits.max_abs_reward, "max_abs_reward"))
      return r;
  }
  // R must be Eq. 7 of the sample's own fields (computed in double, stored as float: a few ulps).
  for (uint64_t t = 0; t < n; ++t) {
    const double expected = common::FlamReward(s.task_reward()[t], s.stab_reward()[t], s.lambda(),
                                               s.expected_return(), s.max_episode_length());
    if (std::fabs(s.reward()[t] - expected) > 1e-4 * (1.0 + std::fabs(expected))) {
      return Reject(RejectReason::kInconsistent,
                    fmt::format("reward[{}] is {:g}, but Eq. 7 of the sample's own fields gives "
                                "{:g} (R_T {:g} + lambda {:g} * q {:g} / l_e {:g} * R_S {:g})",
                                t, s.reward()[t], expected, s.task_reward()[t], s.lambda(),
                                s.expected_return(), s.max_episode_length(), s.stab_reward()[t]));
    }
  }
  return std::nullopt;
}

std::optional<Rejection> Validate(const msg::PolicyWeights& s, const SampleLimits& limits) {
  if (auto r = CheckHeader(s.header(), /*needs_task=*/true)) return r;
  if (s.header().policy_version() == 0) {
    return Reject(RejectReason::kBadField,
                  "header.policy_version is 0 (weights versions start at 1)");
  }
  if (s.data().size() > msg::kMaxWeightFloats) {
    return Reject(RejectReason::kSizeMismatch, fmt::format("data has {} values, the limit is {}",
                                                           s.data().size(), msg::kMaxWeightFloats));
  }
  uint64_t numel = 0;
  for (uint32_t n : s.tensor_numel()) numel += n;
  if (auto r = CheckLength("data", s.data().size(), numel, "sum of tensor_numel")) return r;
  if (!Within(Span(s.data()), limits.max_abs_weight)) {
    if (auto r = CheckFinite("data", Span(s.data()))) return r;
    if (auto r = CheckMagnitude("data", Span(s.data()), limits.max_abs_weight, "max_abs_weight"))
      return r;
  }
  // A NUL would end the JSON early for the parser (what follows it is never read) and does not
  // survive re-serialization: not text.
  if (const size_t nul = s.model_spec().find('\0'); nul != std::string::npos) {
    return Reject(
        RejectReason::kBadField,
        fmt::format("model_spec holds a NUL byte at offset {} of {}", nul, s.model_spec().size()));
  }
  const auto spec = nlohmann::json::parse(s.model_spec(), nullptr, /*allow_exceptions=*/false);
  if (!spec.is_object()) {
    return Reject(RejectReason::kBadField,
                  fmt::format("model_spec is not a JSON object ({} bytes)", s.model_spec().size()));
  }
  return std::nullopt;
}

std::optional<Rejection> Validate(const msg::ProcessStatus& s, const SampleLimits& /*limits*/) {
  if (auto r = CheckHeader(s.header(), /*needs_task=*/false)) return r;
  const std::string_view role = s.role().c_str();
  if (role != "actor" && role != "learner" && role != "reward" && role != "launcher") {
    return Reject(RejectReason::kBadField,
                  fmt::format("role is '{}', allowed are actor, learner, reward, launcher", role));
  }
  const std::string_view state = s.state().c_str();
  if (state != "starting" && state != "seeding" && state != "running" && state != "stopping") {
    return Reject(
        RejectReason::kBadField,
        fmt::format("state is '{}', allowed are starting, seeding, running, stopping", state));
  }
  if (auto r = CheckBound("metrics count", s.metrics().size(), 0, msg::kMaxStatusMetrics)) return r;
  if (auto r =
          CheckBound("recent_returns count", s.recent_returns().size(), 0, msg::kMaxRecentReturns))
    return r;
  for (const auto& m : s.metrics()) {
    if (m.name().size() == 0) return Reject(RejectReason::kBadField, "a metric has an empty name");
    if (!std::isfinite(m.value())) {
      return Reject(RejectReason::kNonFinite,
                    fmt::format("metric '{}' is {} (must be finite)", m.name().c_str(), m.value()));
    }
  }
  return CheckFinite("recent_returns", Span(s.recent_returns()));
}

std::optional<Rejection> CheckAdmitted(uint32_t actor_id, const common::IdSet& admitted,
                                       std::string_view actor_ids) {
  if (admitted.Contains(actor_id)) return std::nullopt;
  return Reject(RejectReason::kForeignWriter,
                fmt::format("segment of actor {}, which run.actor_ids '{}' does not admit",
                            actor_id, actor_ids));
}

}  // namespace flam::transport
