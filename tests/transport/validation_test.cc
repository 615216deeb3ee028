#include "transport/validation.h"

#include <gtest/gtest.h>
#include <spdlog/sinks/ringbuffer_sink.h>
#include <spdlog/spdlog.h>

#include <cfloat>
#include <cmath>
#include <limits>

#include "tests/transport/test_samples.h"

namespace flam::transport {
namespace {

using testing::MakeLabelled;
using testing::MakeSegment;
using testing::MakeStatus;
using testing::MakeWeights;

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

// The reason Validate gives, or kCount for an accepted sample.
template <class T>
RejectReason ReasonOf(const T& sample) {
  const auto r = Validate(sample);
  return r ? r->reason : RejectReason::kCount;
}

template <class T>
std::string DetailOf(const T& sample) {
  const auto r = Validate(sample);
  return r ? r->detail : "";
}

TEST(ValidationTest, WellFormedSamplesOfEveryTypePass) {
  EXPECT_EQ(ReasonOf(MakeSegment(1, 0)), RejectReason::kCount) << DetailOf(MakeSegment(1, 0));
  EXPECT_EQ(ReasonOf(MakeLabelled(1, 0)), RejectReason::kCount) << DetailOf(MakeLabelled(1, 0));
  EXPECT_EQ(ReasonOf(MakeWeights(1, 10)), RejectReason::kCount) << DetailOf(MakeWeights(1, 10));
  EXPECT_EQ(ReasonOf(MakeStatus(1)), RejectReason::kCount) << DetailOf(MakeStatus(1));
}

TEST(ValidationTest, AnotherFormatVersionIsRejectedOnEveryType) {
  auto s = MakeSegment(1, 0, 2, 3, 2);
  s.header().format_version(msg::kFormatVersion + 1);
  EXPECT_EQ(ReasonOf(s), RejectReason::kFormatVersion);
  auto l = MakeLabelled(1, 0);
  l.header().format_version(0);
  EXPECT_EQ(ReasonOf(l), RejectReason::kFormatVersion);
  auto w = MakeWeights(1, 4);
  w.header().format_version(0);
  EXPECT_EQ(ReasonOf(w), RejectReason::kFormatVersion);
  auto st = MakeStatus(1);
  st.header().format_version(0);
  EXPECT_EQ(ReasonOf(st), RejectReason::kFormatVersion);
}

TEST(ValidationTest, SegmentSequencesMustMatchTheirSizeFields) {
  auto obs = MakeSegment(1, 0, 2, 3, 2);
  obs.obs().pop_back();
  EXPECT_EQ(ReasonOf(obs), RejectReason::kSizeMismatch);
  EXPECT_EQ(DetailOf(obs), "obs has 8 values, expected 9 ((n_steps + 1) x obs_dim)");
  auto action = MakeSegment(1, 0, 2, 3, 2);
  action.action().push_back(0.0f);
  EXPECT_EQ(ReasonOf(action), RejectReason::kSizeMismatch);
  auto reward = MakeSegment(1, 0, 2, 3, 2);
  reward.task_reward().clear();
  EXPECT_EQ(ReasonOf(reward), RejectReason::kSizeMismatch);
  auto pose = MakeSegment(1, 0, 2, 3, 2);
  pose.pose().resize(3 * 27);
  EXPECT_EQ(ReasonOf(pose), RejectReason::kSizeMismatch);
  auto pose_dim = MakeSegment(1, 0, 2, 3, 2);
  pose_dim.pose_dim(27);
  EXPECT_EQ(ReasonOf(pose_dim), RejectReason::kSizeMismatch);
}

TEST(ValidationTest, SizeFieldsBeyondTheLimitsAreRejectedBeforeTheSequencesAreTrusted) {
  auto empty = MakeSegment(1, 0, 2, 3, 2);
  empty.n_steps(0);
  EXPECT_EQ(ReasonOf(empty), RejectReason::kSizeMismatch);
  EXPECT_EQ(DetailOf(empty), "n_steps is 0, allowed is [1, 1000]");
  auto steps = MakeSegment(1, 0, 2, 3, 2);
  steps.n_steps(msg::kMaxSegmentSteps + 1);
  EXPECT_EQ(ReasonOf(steps), RejectReason::kSizeMismatch);
  auto obs_dim = MakeSegment(1, 0, 2, 3, 2);
  obs_dim.obs_dim(msg::kMaxObsDim + 1);
  EXPECT_EQ(ReasonOf(obs_dim), RejectReason::kSizeMismatch);
  auto action_dim = MakeLabelled(1, 0);
  action_dim.action_dim(msg::kMaxActionDim + 1);
  EXPECT_EQ(ReasonOf(action_dim), RejectReason::kSizeMismatch);
  // A whole episode (kMaxSegmentSteps) is still accepted.
  EXPECT_EQ(ReasonOf(MakeSegment(1, 0, msg::kMaxSegmentSteps, 2, 2)), RejectReason::kCount);
}

TEST(ValidationTest, NonFiniteValuesAreRejectedAndNamed) {
  auto obs = MakeSegment(1, 0, 2, 3, 2);
  obs.obs()[4] = kNaN;
  EXPECT_EQ(ReasonOf(obs), RejectReason::kNonFinite);
  EXPECT_EQ(DetailOf(obs), "obs[4] is nan (must be finite)");
  auto action = MakeSegment(1, 0, 2, 3, 2);
  action.action()[0] = kInf;
  EXPECT_EQ(ReasonOf(action), RejectReason::kNonFinite);
  auto reward = MakeSegment(1, 0, 2, 3, 2);
  reward.task_reward()[1] = -kInf;
  EXPECT_EQ(ReasonOf(reward), RejectReason::kNonFinite);
  auto pose = MakeSegment(1, 0, 2, 3, 2);
  pose.pose().back() = kNaN;
  EXPECT_EQ(ReasonOf(pose), RejectReason::kNonFinite);
  auto stab = MakeLabelled(1, 0);
  stab.stab_reward()[2] = kNaN;
  EXPECT_EQ(ReasonOf(stab), RejectReason::kNonFinite);
  auto lambda = MakeLabelled(1, 0);
  lambda.lambda(kInf);
  EXPECT_EQ(ReasonOf(lambda), RejectReason::kNonFinite);
  auto weights = MakeWeights(1, 10);
  weights.data()[9] = kNaN;
  EXPECT_EQ(ReasonOf(weights), RejectReason::kNonFinite);
  EXPECT_EQ(DetailOf(weights), "data[9] is nan (must be finite)");
  auto metric = MakeStatus(1);
  metric.metrics()[1].value(std::numeric_limits<double>::infinity());
  EXPECT_EQ(ReasonOf(metric), RejectReason::kNonFinite);
  auto returns = MakeStatus(1);
  returns.recent_returns()[0] = kNaN;
  EXPECT_EQ(ReasonOf(returns), RejectReason::kNonFinite);
}

TEST(ValidationTest, ASampleWithSeveralFaultsIsRejectedForTheFirstInCheckingOrder) {
  // Every array is checked for non-finite values before any is checked against its bound, and a
  // labelled segment's scalars in between, whichever array holds the fault.
  auto segment = MakeSegment(1, 0, 2, 3, 2);
  segment.obs()[1] = 1e30f;
  segment.action()[2] = kNaN;
  EXPECT_EQ(DetailOf(segment), "action[2] is nan (must be finite)");
  segment.action()[2] = 1.5f;
  segment.task_reward()[0] = -kInf;
  EXPECT_EQ(DetailOf(segment), "task_reward[0] is -inf (must be finite)");
  segment.task_reward()[0] = 0.0f;
  EXPECT_EQ(DetailOf(segment), "action[2] is 1.5 (allowed is [-1, 1])");
  auto labelled = MakeLabelled(1, 0);
  labelled.reward()[0] = 1e30f;
  labelled.lambda(kNaN);
  EXPECT_EQ(DetailOf(labelled), "lambda is nan (must be finite)");
  // A value beyond every float bound is still non-finite, not out of range.
  SampleLimits unbounded;
  unbounded.max_abs_obs = 1e300;
  auto pose = MakeSegment(1, 0, 2, 3, 2);
  pose.pose()[3] = kInf;
  ASSERT_TRUE(Validate(pose, unbounded).has_value());
  EXPECT_EQ(Validate(pose, unbounded)->detail, "pose[3] is inf (must be finite)");
}

TEST(ValidationTest, AValueBeyondItsBoundIsFoundAtEveryPositionOfArraysOfEveryLength) {
  // The bound check runs in blocks with a tail; every position of either must be checked.
  for (size_t n : {1, 2, 63, 64, 65, 127, 128, 200}) {
    for (size_t k = 0; k < n; ++k) {
      auto huge = MakeWeights(1, n);
      huge.data()[k] = -2e6f;
      EXPECT_EQ(ReasonOf(huge), RejectReason::kOutOfRange) << "n " << n << ", k " << k;
      auto nan = MakeWeights(1, n);
      nan.data()[k] = kNaN;
      EXPECT_EQ(ReasonOf(nan), RejectReason::kNonFinite) << "n " << n << ", k " << k;
      auto edge = MakeWeights(1, n);
      edge.data()[k] = 1e6f;  // at the bound: accepted
      EXPECT_EQ(ReasonOf(edge), RejectReason::kCount) << "n " << n << ", k " << k;
    }
  }
}

TEST(ValidationTest, ActionsMustLieInTheClosedUnitInterval) {
  auto edge = MakeSegment(1, 0, 2, 3, 2);
  edge.action()[0] = -1.0f;
  edge.action()[1] = 1.0f;
  EXPECT_EQ(ReasonOf(edge), RejectReason::kCount);
  auto above = MakeSegment(1, 0, 2, 3, 2);
  above.action()[3] = std::nextafter(1.0f, 2.0f);
  EXPECT_EQ(ReasonOf(above), RejectReason::kOutOfRange);
  auto below = MakeLabelled(1, 0);
  below.action()[0] = -1.5f;
  EXPECT_EQ(ReasonOf(below), RejectReason::kOutOfRange);
  EXPECT_EQ(DetailOf(below), "action[0] is -1.5 (allowed is [-1, 1])");
}

TEST(ValidationTest, BadFieldsAreRejected) {
  auto task = MakeSegment(1, 0, 2, 3, 2);
  task.header().task_id("");
  EXPECT_EQ(ReasonOf(task), RejectReason::kBadField);
  auto end = MakeSegment(1, 0, 2, 3, 2);
  end.last_in_episode(false);
  end.terminated(true);
  EXPECT_EQ(ReasonOf(end), RejectReason::kBadField);
  auto prior = MakeLabelled(1, 0);
  prior.prior_version("");
  EXPECT_EQ(ReasonOf(prior), RejectReason::kBadField);
  auto version = MakeWeights(1, 4);
  version.header().policy_version(0);
  EXPECT_EQ(ReasonOf(version), RejectReason::kBadField);
  auto spec = MakeWeights(1, 4);
  spec.model_spec("{\"latent_dim\": 5");
  EXPECT_EQ(ReasonOf(spec), RejectReason::kBadField);
  spec.model_spec("[1, 2]");
  EXPECT_EQ(ReasonOf(spec), RejectReason::kBadField);
  // Found by tests/fuzz/wire_fuzzer: JSON followed by a NUL and anything parsed as the JSON alone.
  spec.model_spec(std::string("{\"latent_dim\": 5}\0garbage", 25));
  EXPECT_EQ(ReasonOf(spec), RejectReason::kBadField);
  auto role = MakeStatus(1);
  role.role("robot");
  EXPECT_EQ(ReasonOf(role), RejectReason::kBadField);
  auto state = MakeStatus(1);
  state.state("dancing");
  EXPECT_EQ(ReasonOf(state), RejectReason::kBadField);
  auto metric = MakeStatus(1);
  metric.metrics()[0].name("");
  EXPECT_EQ(ReasonOf(metric), RejectReason::kBadField);
}

TEST(ValidationTest, LabelledSegmentsNeedEveryRewardSequenceAndAPositiveEpisodeLength) {
  auto stab = MakeLabelled(1, 0);
  stab.stab_reward().pop_back();
  EXPECT_EQ(ReasonOf(stab), RejectReason::kSizeMismatch);
  auto reward = MakeLabelled(1, 0);
  reward.reward().pop_back();
  EXPECT_EQ(ReasonOf(reward), RejectReason::kSizeMismatch);
  auto joints = MakeLabelled(1, 0);
  joints.similar_joints().push_back(1);
  EXPECT_EQ(ReasonOf(joints), RejectReason::kSizeMismatch);
  auto length = MakeLabelled(1, 0);
  length.max_episode_length(0.0f);
  EXPECT_EQ(ReasonOf(length), RejectReason::kOutOfRange);
}

TEST(ValidationTest, WeightsMustAddUpToTheirTensorSizes) {
  auto w = MakeWeights(1, 10);
  w.tensor_numel()[1] += 1;
  EXPECT_EQ(ReasonOf(w), RejectReason::kSizeMismatch);
  EXPECT_EQ(DetailOf(w), "data has 10 values, expected 11 (sum of tensor_numel)");
  // Seed-phase weights may carry no tensors at all.
  auto empty = MakeWeights(1, 0);
  empty.tensor_numel().clear();
  EXPECT_EQ(ReasonOf(empty), RejectReason::kCount);
}

// A hostile writer's well-formed, finite samples: values no real run produces.
TEST(ValidationTest, HugeFiniteValuesAreRejectedBeyondTheConfiguredLimits) {
  const SampleLimits limits;  // 1e6 each
  auto obs = MakeSegment(1, 0);
  obs.obs()[3] = 1e30f;
  ASSERT_TRUE(Validate(obs, limits).has_value());
  EXPECT_EQ(Validate(obs, limits)->reason, RejectReason::kOutOfRange);
  EXPECT_EQ(Validate(obs, limits)->detail,
            "obs[3] is 1e+30, beyond transport.limits.max_abs_obs = 1e+06");
  auto pose = MakeSegment(1, 0);
  pose.pose()[0] = -2e6f;
  EXPECT_EQ(ReasonOf(pose), RejectReason::kOutOfRange);
  auto task_reward = MakeSegment(1, 0);
  task_reward.task_reward()[0] = 1e7f;
  EXPECT_EQ(ReasonOf(task_reward), RejectReason::kOutOfRange);
  auto labelled = MakeLabelled(1, 0);
  labelled.obs()[0] = 1e30f;
  EXPECT_EQ(ReasonOf(labelled), RejectReason::kOutOfRange);
  auto weights = MakeWeights(1, 10);
  weights.data()[4] = -1e30f;
  EXPECT_EQ(ReasonOf(weights), RejectReason::kOutOfRange);
  // The limits are configuration: a run that needs larger values raises them.
  SampleLimits loose;
  loose.max_abs_obs = 1e31;
  EXPECT_FALSE(Validate(obs, loose).has_value());
  // Values at the limit pass.
  auto edge = MakeSegment(1, 0);
  edge.obs()[0] = 1e6f;
  edge.obs()[1] = -1e6f;
  EXPECT_EQ(ReasonOf(edge), RejectReason::kCount);
  // The next float above the limit does not, whatever the sign.
  edge.obs()[1] = -std::nextafter(1e6f, 2e6f);
  EXPECT_EQ(ReasonOf(edge), RejectReason::kOutOfRange);
  // A limit that is no float value bounds like the largest float below it.
  SampleLimits between;
  between.max_abs_obs = 1e6 + 0.01;  // floats near 1e6 are 0.0625 apart
  edge.obs()[1] = 1e6f;
  EXPECT_FALSE(Validate(edge, between).has_value());
  edge.obs()[1] = std::nextafter(1e6f, 2e6f);
  EXPECT_TRUE(Validate(edge, between).has_value());
  // A limit beyond the float range admits every finite value.
  SampleLimits unbounded;
  unbounded.max_abs_obs = 1e300;
  unbounded.max_abs_reward = 1e300;
  edge.obs()[1] = -FLT_MAX;
  EXPECT_FALSE(Validate(edge, unbounded).has_value());
}

TEST(ValidationTest, SegmentsLongerThanTheRunsLsAreRejected) {
  SampleLimits limits;
  limits.segment_steps = 145;  // l_s of the run (run.segment_steps)
  EXPECT_FALSE(Validate(MakeSegment(1, 0, 145), limits).has_value());
  const auto long_segment = Validate(MakeSegment(1, 0, 146), limits);
  ASSERT_TRUE(long_segment.has_value());
  EXPECT_EQ(long_segment->reason, RejectReason::kSizeMismatch);
  EXPECT_EQ(long_segment->detail,
            "n_steps is 146, but this run's segments have at most 145 (run.segment_steps, l_s)");
  EXPECT_TRUE(Validate(MakeLabelled(1, 0, 1000), limits).has_value());
  EXPECT_FALSE(Validate(MakeLabelled(1, 0, 145), limits).has_value());
}

TEST(ValidationTest, ALabelledRewardMustBeEq7OfTheSamplesOwnFields) {
  auto forged = MakeLabelled(1, 0);
  forged.reward()[2] = 100.0f;  // R = 100 whatever R_T and R_S say
  const auto r = Validate(forged);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->reason, RejectReason::kInconsistent);
  EXPECT_NE(r->detail.find("reward[2] is 100, but Eq. 7 of the sample's own fields gives"),
            std::string::npos)
      << r->detail;
  // A changed lambda without the matching R is just as inconsistent.
  auto lambda = MakeLabelled(1, 0);
  lambda.lambda(1.0f);
  EXPECT_EQ(ReasonOf(lambda), RejectReason::kInconsistent);
  // Float rounding of R (computed in double by the reward service) is not an inconsistency.
  auto rounded = MakeLabelled(1, 0);
  rounded.reward()[3] = std::nextafter(rounded.reward()[3], 1e9f);
  EXPECT_EQ(ReasonOf(rounded), RejectReason::kCount);
}

TEST(ValidationTest, StatusListsAreBounded) {
  auto metrics = MakeStatus(1);
  metrics.metrics().resize(msg::kMaxStatusMetrics + 1, metrics.metrics()[0]);
  EXPECT_EQ(ReasonOf(metrics), RejectReason::kSizeMismatch);
  auto returns = MakeStatus(1);
  returns.recent_returns().resize(msg::kMaxRecentReturns + 1, 1.0f);
  EXPECT_EQ(ReasonOf(returns), RejectReason::kSizeMismatch);
}

TEST(RejectionCounterTest, ReasonNamesAreStableSnakeCase) {
  EXPECT_EQ(ReasonName(RejectReason::kFormatVersion), "format_version");
  EXPECT_EQ(ReasonName(RejectReason::kSizeMismatch), "size_mismatch");
  EXPECT_EQ(ReasonName(RejectReason::kNonFinite), "non_finite");
  EXPECT_EQ(ReasonName(RejectReason::kOutOfRange), "out_of_range");
  EXPECT_EQ(ReasonName(RejectReason::kBadField), "bad_field");
  EXPECT_EQ(ReasonName(RejectReason::kUnknownTask), "unknown_task");
  EXPECT_EQ(ReasonName(RejectReason::kWrongShape), "wrong_shape");
  EXPECT_EQ(ReasonName(RejectReason::kDuplicate), "duplicate");
  EXPECT_EQ(ReasonName(RejectReason::kForeignWriter), "foreign_writer");
  EXPECT_EQ(ReasonName(RejectReason::kInconsistent), "inconsistent");
}

TEST(RejectionCounterTest, CountsEveryRejectionButLogsEachReasonOnce) {
  auto sink = std::make_shared<spdlog::sinks::ringbuffer_sink_mt>(16);
  auto previous = spdlog::default_logger();
  spdlog::set_default_logger(std::make_shared<spdlog::logger>("capture", sink));

  RejectionCounter counter("test/counts-once");
  counter.Count(RejectReason::kNonFinite, "obs[1] is nan");
  counter.Count(RejectReason::kNonFinite, "obs[2] is nan");
  counter.Count(RejectReason::kNonFinite, "obs[3] is nan");
  counter.Count(RejectReason::kDuplicate, "segment (1, 2, 3) again");
  const RejectionCounts counts = counter.Snapshot();
  spdlog::set_default_logger(previous);

  EXPECT_EQ(counts[RejectReason::kNonFinite], 3u);
  EXPECT_EQ(counts[RejectReason::kDuplicate], 1u);
  EXPECT_EQ(counts[RejectReason::kSizeMismatch], 0u);
  EXPECT_EQ(counts.Total(), 4u);
  const auto lines = sink->last_formatted();
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_NE(lines[0].find("test/counts-once: rejected a sample (non_finite): obs[1] is nan"),
            std::string::npos)
      << lines[0];
  EXPECT_NE(lines[1].find("(duplicate)"), std::string::npos) << lines[1];
}

}  // namespace
}  // namespace flam::transport
