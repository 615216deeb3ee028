#include "learner/service/ingest.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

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

// Actors that each send a 100-step segment every `period_s` seconds, episodes of 10 segments, for
// `seconds`; every segment goes through the gate as the learner's ingest does (Knows: nothing of
// the episode ingested before). Returns the steps admitted per actor after `count_from_s`.
struct Sender {
  uint32_t actor;
  double period_s;
  double stop_s = 1e9;  // sends nothing from then on
};
std::map<uint32_t, double> Simulate(ShareGate& gate, const std::vector<Sender>& senders,
                                    double seconds, double count_from_s,
                                    std::map<uint32_t, double>* offered = nullptr) {
  constexpr uint32_t kSteps = 100, kSegments = 10;
  std::map<uint32_t, double> admitted, next_s;
  std::map<uint32_t, uint64_t> episode;
  std::map<uint32_t, uint32_t> index;
  std::set<std::pair<uint32_t, uint64_t>> known;
  for (double t = 0; t < seconds; t += 0.01) {
    for (const Sender& s : senders) {
      if (t < next_s[s.actor] || t >= s.stop_s) continue;
      next_s[s.actor] = t + s.period_s;
      const uint32_t i = index[s.actor];
      const SegmentId id{s.actor, episode[s.actor],  i, uint64_t{i} * kSteps,
                         kSteps,  i == kSegments - 1};
      const bool is_new = known.count({id.actor, id.episode}) == 0;
      if (gate.Admit(id, is_new, t)) {
        known.insert({id.actor, id.episode});
        gate.Add(id.actor, kSteps, t);
        if (t >= count_from_s) admitted[s.actor] += kSteps;
      }
      if (offered != nullptr && t >= count_from_s) (*offered)[s.actor] += kSteps;
      if (id.last) {
        ++episode[s.actor];
        index[s.actor] = 0;
      } else {
        ++index[s.actor];
      }
    }
  }
  return admitted;
}

// Fairness: one writer cannot take the step budget from the others. A flooder at 10x the rate of
// two actors gets about factor x their mean (at most that plus the slack and one episode), and the
// two lose nothing.
TEST(ShareGateTest, AFloodingActorGetsAtMostItsShareAndTheOthersLoseNothing) {
  ShareGate gate(3);
  std::map<uint32_t, double> offered;
  const auto got = Simulate(gate, {{0, 1.0}, {1, 1.0}, {7, 0.1}}, 900, 300, &offered);
  EXPECT_EQ(got.at(0), offered.at(0));
  EXPECT_EQ(got.at(1), offered.at(1));
  const double mean = (got.at(0) + got.at(1)) / 2;
  EXPECT_LE(got.at(7), 3.5 * mean) << "offered " << offered.at(7);
  EXPECT_GE(got.at(7), 2.5 * mean) << "held back below its share";
  EXPECT_LT(got.at(7), 0.4 * offered.at(7));
}

TEST(ShareGateTest, AnActorAloneOrLeftAloneIsNeverHeldBack) {
  ShareGate alone(3);
  std::map<uint32_t, double> offered;
  const auto got_alone = Simulate(alone, {{0, 0.05}}, 300, 0, &offered);
  EXPECT_EQ(got_alone.at(0), offered.at(0));
  // Its peer stops at 100 s; the peer's tally, decaying, must not hold the remaining one back.
  ShareGate left(3);
  offered.clear();
  const auto got_left = Simulate(left, {{0, 1.0}, {1, 1.0, 100}}, 400, 0, &offered);
  EXPECT_EQ(got_left.at(0), offered.at(0));
}

TEST(ShareGateTest, ActorsOfUnequalSpeedWithinTheFactorAreNotHeldBack) {
  ShareGate gate(3);
  std::map<uint32_t, double> offered;
  const auto got = Simulate(gate, {{0, 1.0}, {1, 0.5}, {2, 1.5}}, 600, 0, &offered);
  for (uint32_t a : {0u, 1u, 2u}) EXPECT_EQ(got.at(a), offered.at(a)) << "actor " << a;
  ShareGate off(0);
  offered.clear();
  const auto unbounded = Simulate(off, {{0, 1.0}, {7, 0.01}}, 200, 0, &offered);
  EXPECT_EQ(unbounded.at(7), offered.at(7)) << "factor 0 bounds nothing";
}

// The decision is made at an episode's first segment: a started episode is taken whole, a refused
// one is refused whole, and its last segment ends the refusal.
TEST(ShareGateTest, EpisodesAreTakenOrRefusedWhole) {
  ShareGate gate(1);
  gate.Add(0, 100, 0);
  gate.Add(7, 100 + ShareGate::kSlackSteps, 0);
  const SegmentId start{7, 1, 0, 0, 10, false}, middle{7, 1, 1, 10, 10, false},
      last{7, 1, 2, 20, 10, true};
  EXPECT_TRUE(gate.Admit(start, true, 0)) << "within factor x mean + slack";
  gate.Add(7, 500, 0);
  EXPECT_TRUE(gate.Admit(middle, false, 0)) << "a started episode is taken whole";
  const SegmentId next{7, 2, 0, 0, 10, false};
  EXPECT_FALSE(gate.Admit(next, true, 0));
  EXPECT_FALSE(gate.Admit({7, 2, 1, 10, 10, false}, false, 0)) << "refused whole";
  EXPECT_FALSE(gate.Admit({7, 2, 2, 20, 10, true}, false, 0));
  EXPECT_TRUE(gate.Admit(last, false, 0)) << "episode 1 is still taken";
  // Later, with the flood decayed and actor 0 still sending, a new episode is taken again.
  gate.Add(0, 100, 300);
  EXPECT_NEAR(gate.Recent(7, 300), 1600 * std::exp(-300 / ShareGate::kWindowS), 1e-6);
  EXPECT_TRUE(gate.Admit({7, 3, 0, 0, 10, false}, true, 300));
  EXPECT_FALSE(gate.MeanOfOthers(0, 1000).has_value()) << "actor 7 went away";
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
