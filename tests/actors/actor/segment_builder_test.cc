#include "actors/actor/segment_builder.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "transport/validation.h"

namespace flam::actor {
namespace {

using ::testing::ElementsAre;

constexpr int kObs = 2;
constexpr int kAct = 1;
constexpr int kSteps = 3;  // l_s of these tests

// The observation, pose and action of step t carry t, so that rows can be traced.
std::vector<float> Obs(int t) { return {static_cast<float>(t), static_cast<float>(-t)}; }
std::array<float, msg::kRobotPoseDim> Pose(int t) {
  std::array<float, msg::kRobotPoseDim> p{};
  p.fill(static_cast<float>(t) * 0.01f);
  return p;
}
std::vector<float> Action(int t) { return {static_cast<float>(t % 3) * 0.5f - 0.5f}; }

SegmentBuilder Builder() {
  return SegmentBuilder({4, 1, "dmc-cartpole-swingup-v0", kObs, kAct, kSteps});
}

// Runs one episode of `length` steps (ended by the env with `terminated` / a time limit) and
// returns every segment it produced.
std::vector<msg::TrajectorySegment> Episode(SegmentBuilder& b, uint64_t id, int length,
                                            bool terminated, uint32_t version = 0) {
  b.BeginEpisode(id, 1000 + id, false, Obs(0), Pose(0));
  std::vector<msg::TrajectorySegment> out;
  for (int t = 1; t <= length; ++t) {
    const bool end = t == length;
    b.AddStep(Action(t), 0.1f * t, Obs(t), Pose(t), version, end && terminated, end && !terminated);
    while (b.has_ready()) out.push_back(b.TakeReady());
  }
  return out;
}

TEST(SegmentBuilderTest, CutsAnEpisodeIntoSegmentsOfLsStepsAndAShorterLastOne) {
  SegmentBuilder b = Builder();
  const auto segs = Episode(b, 7, 7, /*terminated=*/false);
  ASSERT_EQ(segs.size(), 3u);
  std::vector<uint32_t> n, index;
  std::vector<uint64_t> first;
  for (const auto& s : segs) {
    n.push_back(s.n_steps());
    index.push_back(s.header().segment_index());
    first.push_back(s.header().first_step());
    EXPECT_EQ(s.header().episode_id(), 7u);
    EXPECT_EQ(s.header().seed(), 1007u);
    EXPECT_EQ(s.header().task_id().to_string(), "dmc-cartpole-swingup-v0");
    EXPECT_EQ(s.actor_id(), 4u);
    EXPECT_EQ(s.env_index(), 1u);
    EXPECT_EQ(s.obs().size(), (s.n_steps() + 1) * kObs);
    EXPECT_EQ(s.pose().size(), (s.n_steps() + 1) * msg::kRobotPoseDim);
    EXPECT_EQ(s.action().size(), s.n_steps() * kAct);
    EXPECT_EQ(s.task_reward().size(), s.n_steps());
    msg::TrajectorySegment stamped = s;  // Writer::Write stamps the format version
    stamped.header().format_version(msg::kFormatVersion);
    const auto rejection = transport::Validate(stamped);
    EXPECT_FALSE(rejection.has_value()) << rejection->detail;
  }
  EXPECT_THAT(n, ElementsAre(3u, 3u, 1u));
  EXPECT_THAT(index, ElementsAre(0u, 1u, 2u));
  EXPECT_THAT(first, ElementsAre(0u, 3u, 6u));
  EXPECT_FALSE(segs[0].last_in_episode());
  EXPECT_FALSE(segs[1].last_in_episode());
  EXPECT_TRUE(segs[2].last_in_episode());
  EXPECT_TRUE(segs[2].truncated());
  EXPECT_FALSE(segs[2].terminated());
}

TEST(SegmentBuilderTest, ConsecutiveSegmentsShareTheBoundaryObservationAndPose) {
  SegmentBuilder b = Builder();
  const auto segs = Episode(b, 1, 7, false);
  // Segment 1 starts at o_3, the last row of segment 0; its rewards are those of steps 4..6.
  EXPECT_THAT(std::vector<float>(segs[0].obs().end() - kObs, segs[0].obs().end()),
              ElementsAre(3.0f, -3.0f));
  EXPECT_THAT(std::vector<float>(segs[1].obs().begin(), segs[1].obs().begin() + kObs),
              ElementsAre(3.0f, -3.0f));
  EXPECT_FLOAT_EQ(segs[1].pose()[0], 0.03f);
  EXPECT_THAT(segs[1].task_reward(), ElementsAre(0.4f, 0.5f, 0.6f));
  EXPECT_THAT(segs[2].obs(), ElementsAre(6.0f, -6.0f, 7.0f, -7.0f));
}

TEST(SegmentBuilderTest, AFullSegmentWaitsForTheNextStepBeforeItIsHandedOut) {
  SegmentBuilder b = Builder();
  b.BeginEpisode(1, 1, false, Obs(0), Pose(0));
  for (int t = 1; t <= kSteps; ++t) b.AddStep(Action(t), 0, Obs(t), Pose(t), 0, false, false);
  EXPECT_FALSE(b.has_ready());
  b.AddStep(Action(4), 0, Obs(4), Pose(4), 0, false, false);
  ASSERT_EQ(b.ready_count(), 1u);
  EXPECT_FALSE(b.TakeReady().last_in_episode());
}

TEST(SegmentBuilderTest, AnEpisodeEndingOnASegmentBoundaryEndsWithAFullLastSegment) {
  SegmentBuilder b = Builder();
  const auto segs = Episode(b, 1, 6, /*terminated=*/true);
  ASSERT_EQ(segs.size(), 2u);
  EXPECT_EQ(segs[1].n_steps(), 3u);
  EXPECT_TRUE(segs[1].last_in_episode());
  EXPECT_TRUE(segs[1].terminated());
  EXPECT_FALSE(segs[1].truncated());
  EXPECT_FALSE(b.in_episode());
}

TEST(SegmentBuilderTest, StoppingAfterAFullSegmentMarksThatSegmentAsTheLast) {
  SegmentBuilder b = Builder();
  b.BeginEpisode(1, 1, false, Obs(0), Pose(0));
  for (int t = 1; t <= 2 * kSteps; ++t) b.AddStep(Action(t), 0, Obs(t), Pose(t), 0, false, false);
  ASSERT_TRUE(b.EndEpisodeTruncated());
  ASSERT_EQ(b.ready_count(), 2u);
  EXPECT_FALSE(b.TakeReady().last_in_episode());
  const auto last = b.TakeReady();
  EXPECT_EQ(last.n_steps(), 3u);
  EXPECT_TRUE(last.last_in_episode());
  EXPECT_TRUE(last.truncated());
  EXPECT_FALSE(last.terminated());
}

TEST(SegmentBuilderTest, StoppingBeforeTheFirstStepPublishesNothing) {
  SegmentBuilder b = Builder();
  b.BeginEpisode(1, 1, false, Obs(0), Pose(0));
  EXPECT_FALSE(b.EndEpisodeTruncated());
  EXPECT_FALSE(b.has_ready());
  EXPECT_FALSE(b.in_episode());
  EXPECT_FALSE(b.EndEpisodeTruncated()) << "outside an episode it is a no-op";
}

TEST(SegmentBuilderTest, ANewEpisodeStartsAtSegmentZeroFromItsResetObservation) {
  SegmentBuilder b = Builder();
  Episode(b, 1, 4, true);
  const auto second = Episode(b, 2, 2, true);
  ASSERT_EQ(second.size(), 1u);
  EXPECT_EQ(second[0].header().episode_id(), 2u);
  EXPECT_EQ(second[0].header().segment_index(), 0u);
  EXPECT_EQ(second[0].header().first_step(), 0u);
  EXPECT_EQ(second[0].header().seed(), 1002u);
  EXPECT_THAT(second[0].obs(), ElementsAre(0.0f, 0.0f, 1.0f, -1.0f, 2.0f, -2.0f));
  EXPECT_NEAR(b.episode_return(), 0.1 + 0.2, 1e-6);
  EXPECT_EQ(b.episode_steps(), 2);
}

TEST(SegmentBuilderTest, ASegmentCarriesThePolicyVersionOfItsFirstStep) {
  SegmentBuilder b = Builder();
  b.BeginEpisode(1, 1, true, Obs(0), Pose(0));
  b.AddStep(Action(1), 0, Obs(1), Pose(1), 4, false, false);
  b.AddStep(Action(2), 0, Obs(2), Pose(2), 5, false, true);
  const auto s = b.TakeReady();
  EXPECT_EQ(s.header().policy_version(), 4u);
  EXPECT_TRUE(s.eval());
}

TEST(SegmentBuilderTest, RejectsWrongSizesAndStepsOutsideAnEpisode) {
  SegmentBuilder b = Builder();
  EXPECT_THROW(b.AddStep(Action(1), 0, Obs(1), Pose(1), 0, false, false), std::logic_error);
  EXPECT_THROW(b.BeginEpisode(1, 1, false, std::vector<float>{1, 2, 3}, Pose(0)),
               std::invalid_argument);
  b.BeginEpisode(1, 1, false, Obs(0), Pose(0));
  EXPECT_THROW(b.BeginEpisode(2, 1, false, Obs(0), Pose(0)), std::logic_error);
  EXPECT_THROW(b.AddStep(std::vector<float>{0, 0}, 0, Obs(1), Pose(1), 0, false, false),
               std::invalid_argument);
  EXPECT_THROW(SegmentBuilder({0, 0, "", kObs, kAct, kSteps}), std::invalid_argument);
  EXPECT_THROW(SegmentBuilder({0, 0, "t", kObs, kAct, 0}), std::invalid_argument);
}

}  // namespace
}  // namespace flam::actor
