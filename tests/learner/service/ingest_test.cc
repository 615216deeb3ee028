#include "learner/service/ingest.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace flam::learner {
namespace {

using ::testing::ElementsAre;

// Segment `index` of episode `episode` of actor 1, 10 steps each; episode length 30.
SegmentId Seg(uint64_t episode, uint32_t index, uint32_t actor = 1) {
  return {actor, episode, index, uint64_t{index} * 10, 10, index == 2};
}

// Plans and commits; returns the plan.
IngestPlan Offer(IngestTracker& t, const SegmentId& id, double now = 0) {
  const IngestPlan plan = t.Plan(id);
  t.Commit(id, plan, now);
  return plan;
}

TEST(IngestTrackerTest, AnEpisodeInOrderIsOnePieceInTheBuffer) {
  IngestTracker t;
  const IngestPlan first = Offer(t, Seg(5, 0));
  EXPECT_EQ(first.decision, IngestDecision::kStartPiece);
  EXPECT_FALSE(first.gap);
  EXPECT_EQ(first.piece, (EpisodeKey{1, 0, 5}));
  const IngestPlan second = Offer(t, Seg(5, 1));
  EXPECT_EQ(second.decision, IngestDecision::kContinue);
  EXPECT_EQ(second.piece, first.piece);
  EXPECT_EQ(second.piece_first_step, 10u);
  EXPECT_EQ(Offer(t, Seg(5, 2)).decision, IngestDecision::kContinue);
  EXPECT_EQ(t.open_pieces(), 0u);
}

TEST(IngestTrackerTest, ReSentSegmentsAreDuplicatesWhileTheEpisodeRunsAndAfterItEnded) {
  IngestTracker t;
  Offer(t, Seg(5, 0));
  Offer(t, Seg(5, 1));
  EXPECT_EQ(t.Plan(Seg(5, 0)).decision, IngestDecision::kDuplicate);
  EXPECT_EQ(t.Plan(Seg(5, 1)).decision, IngestDecision::kDuplicate);
  Offer(t, Seg(5, 2));
  for (uint32_t i = 0; i < 3; ++i)
    EXPECT_EQ(t.Plan(Seg(5, i)).decision, IngestDecision::kDuplicate);
}

TEST(IngestTrackerTest, ALostSegmentStartsAFreshPieceAndAbandonsTheOldOne) {
  IngestTracker t;
  Offer(t, Seg(5, 0));
  const IngestPlan after_gap = Offer(t, Seg(5, 2));  // segment 1 was lost
  EXPECT_EQ(after_gap.decision, IngestDecision::kStartPiece);
  EXPECT_TRUE(after_gap.gap);
  EXPECT_EQ(after_gap.piece, (EpisodeKey{1, 1, 5}));
  EXPECT_EQ(after_gap.piece_first_step, 0u);
  ASSERT_TRUE(after_gap.abandon.has_value());
  EXPECT_EQ(*after_gap.abandon, (EpisodeKey{1, 0, 5}));
  EXPECT_EQ(t.Plan(Seg(5, 1)).decision, IngestDecision::kDuplicate) << "late and behind: dropped";
}

TEST(IngestTrackerTest, JoiningMidEpisodeStartsAPieceAtThatSegment) {
  IngestTracker t;
  const IngestPlan plan = Offer(t, Seg(9, 1));
  EXPECT_EQ(plan.decision, IngestDecision::kStartPiece);
  EXPECT_TRUE(plan.gap);
  EXPECT_FALSE(plan.abandon.has_value());
  EXPECT_EQ(Offer(t, Seg(9, 2)).piece_first_step, 10u) << "relative to the piece's start";
}

TEST(IngestTrackerTest, ActorsAndEpisodesAreTrackedApart) {
  IngestTracker t;
  Offer(t, Seg(5, 0, /*actor=*/1));
  EXPECT_EQ(t.Plan(Seg(5, 0, /*actor=*/2)).decision, IngestDecision::kStartPiece);
  EXPECT_EQ(t.Plan(Seg(6, 0, 1)).decision, IngestDecision::kStartPiece);
}

TEST(IngestTrackerTest, ForgottenFinishedEpisodesStillCountAsDuplicates) {
  IngestTracker t(/*finished_per_actor=*/2);
  for (uint64_t e = 0; e < 4; ++e) {
    for (uint32_t i = 0; i < 3; ++i) Offer(t, Seg(e, i));
  }
  // Episodes 0 and 1 were forgotten; a re-send of them is still recognised.
  EXPECT_EQ(t.Plan(Seg(0, 0)).decision, IngestDecision::kDuplicate);
  EXPECT_EQ(t.Plan(Seg(1, 2)).decision, IngestDecision::kDuplicate);
  EXPECT_EQ(t.Plan(Seg(3, 1)).decision, IngestDecision::kDuplicate);
  EXPECT_EQ(t.Plan(Seg(4, 0)).decision, IngestDecision::kStartPiece);
}

TEST(IngestTrackerTest, ARestoredStateKeepsDuplicatesAndContinuesOpenEpisodesInTheirPiece) {
  IngestTracker t;
  for (uint32_t i = 0; i < 3; ++i) Offer(t, Seg(5, i));
  Offer(t, Seg(6, 0));
  IngestTracker restored;
  restored.Load(t.Save());
  EXPECT_EQ(restored.Plan(Seg(5, 1)).decision, IngestDecision::kDuplicate);
  EXPECT_EQ(restored.Plan(Seg(6, 0)).decision, IngestDecision::kDuplicate);
  // The open piece of episode 6 is in the saved buffer too: segment 1 continues it.
  EXPECT_EQ(restored.open_pieces(), 1u);
  const IngestPlan next = restored.Plan(Seg(6, 1));
  EXPECT_EQ(next.decision, IngestDecision::kContinue);
  EXPECT_EQ(next.piece, (EpisodeKey{1, 0, 6}));
  EXPECT_FALSE(next.gap);
}

TEST(IngestTrackerTest, AVersionOneStateContinuesOpenEpisodesInAFreshPiece) {
  // Checkpoints written before open pieces were saved: the buffer had no open episodes, so the
  // episode continues in a fresh piece.
  IngestTracker restored;
  restored.Load("flam-ingest-tracker 1 1\nactor 1 0 1\nepisode 6 1 10 0 1\n");
  EXPECT_EQ(restored.open_pieces(), 0u);
  const IngestPlan next = restored.Plan(Seg(6, 1));
  EXPECT_EQ(next.decision, IngestDecision::kStartPiece);
  EXPECT_EQ(next.piece, (EpisodeKey{1, 1, 6}));
}

TEST(IngestTrackerTest, LoadRejectsForeignText) {
  IngestTracker t;
  EXPECT_THROW(t.Load("something else"), std::runtime_error);
  EXPECT_THROW(t.Load("flam-ingest-tracker 1 1\nactor 1 0 1\nepisode x\n"), std::runtime_error);
}

TEST(IngestTrackerTest, IdlePiecesExpireAndTheirEpisodesContinueInAFreshPiece) {
  IngestTracker t;
  Offer(t, Seg(5, 0), /*now=*/10);
  Offer(t, Seg(6, 0), /*now=*/100);
  EXPECT_THAT(t.ExpireIdle(/*now_s=*/105, /*max_idle_s=*/60), ElementsAre(EpisodeKey{1, 0, 5}));
  EXPECT_EQ(t.open_pieces(), 1u);
  EXPECT_EQ(t.Plan(Seg(5, 1)).decision, IngestDecision::kStartPiece);
}

msg::LabelledSegment Labelled() {
  msg::LabelledSegment s;
  s.n_steps(2);
  s.task_reward({1.0f, 2.0f});
  s.stab_reward({0.5f, 1.0f});
  s.reward({9.0f, 9.5f});
  s.expected_return(750.0f);   // q of the locomotion tasks (paper §IV-A)
  s.max_episode_length(1000);  // l_e
  return s;
}

TEST(TrainingRewardsTest, UsesTheLabelledRewardOrRecombinesEquation7) {
  std::vector<float> r;
  TrainingRewards(Labelled(), -1, r);
  EXPECT_THAT(r, ElementsAre(9.0f, 9.5f));
  TrainingRewards(Labelled(), 0, r);
  EXPECT_THAT(r, ElementsAre(1.0f, 2.0f)) << "lambda 0 is plain TD-MPC2";
  TrainingRewards(Labelled(), 2, r);
  // R = R_T + 2 * 750 / 1000 * R_S
  EXPECT_THAT(r, ElementsAre(1.0f + 1.5f * 0.5f, 2.0f + 1.5f * 1.0f));
}

TEST(EpisodeTotalsTest, SumsSegmentsAndReportsTheStabilizingShare) {
  EpisodeTotals t;
  auto s = Labelled();
  s.header().policy_version(4);
  std::vector<float> r = {2.0f, 2.0f};  // R_T = 3 of R = 4
  t.Add(s, r);
  t.Add(s, r);
  EXPECT_EQ(t.steps, 4);
  EXPECT_DOUBLE_EQ(t.reward, 8.0);
  EXPECT_DOUBLE_EQ(t.task_reward, 6.0);
  EXPECT_DOUBLE_EQ(t.stab_reward, 3.0);
  EXPECT_DOUBLE_EQ(t.StabShare(), 0.25);
  EXPECT_EQ(t.policy_version, 4u);
  EXPECT_DOUBLE_EQ(EpisodeTotals().StabShare(), 0.0);
}

}  // namespace
}  // namespace flam::learner
