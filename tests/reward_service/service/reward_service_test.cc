#include "reward_service/service/reward_service.h"

#include <gtest/gtest.h>
#include <torch/script.h>
#include <unistd.h>

#include <algorithm>
#include <thread>

#include "common/shutdown.h"
#include "idl/status_names.h"
#include "reward_service/reward/segment_labeler.h"
#include "tests/reward_service/tiny_prior.h"

namespace flam::reward_service {
namespace {

msg::TrajectorySegment Segment(uint32_t actor, const std::string& task, uint32_t n) {
  msg::TrajectorySegment s;
  s.actor_id(actor);
  s.header().task_id(task);
  s.header().episode_id(3);
  s.header().segment_index(actor);
  s.n_steps(n);
  s.obs_dim(1);
  s.action_dim(1);
  s.pose_dim(msg::kRobotPoseDim);
  s.obs(std::vector<float>(n + 1, 0.0f));
  s.action(std::vector<float>(n, 0.0f));
  s.task_reward(std::vector<float>(n, 0.25f));
  std::vector<float> pose;
  for (uint32_t r = 0; r <= n; ++r) {
    std::vector<float> q(msg::kRobotPoseDim, 0.0f);
    q[msg::kPoseBasePos + 2] = 1.0f;
    q[msg::kPoseBaseQuat] = 1.0f;
    pose.insert(pose.end(), q.begin(), q.end());
  }
  s.pose(pose);
  return s;
}

TEST(RewardService, ShardParsingNamesBadValues) {
  EXPECT_EQ(ParseShard("1/3").index, 1u);
  EXPECT_THROW(ParseShard("3/3"), common::ConfigError);
  EXPECT_THROW(ParseShard("a/b"), common::ConfigError);
  EXPECT_EQ(SegmentSeed(0, 1, 2, 3), SegmentSeed(0, 1, 2, 3));
  EXPECT_NE(SegmentSeed(0, 1, 2, 3), SegmentSeed(0, 1, 2, 4));
}

// Loopback only, in a domain and partition of this test's own.
TEST(RewardService, LabelsItsShardRejectsUnknownTasksAndPublishesLabelledSegments) {
  const auto model = std::filesystem::temp_directory_path() / "flam_service_tiny.flamprior";
  WriteModelFile(model, testing::TinyPrior());
  RewardProcessConfig c;
  c.transport.domain = 95;  // this test's own (below the ephemeral port range)
  c.transport.run = "reward_service_test_" + std::to_string(getpid());
  c.reward.prior.model_file = model.string();
  c.reward.shard = "0/2";
  c.reward.max_segments = 2;
  c.reward.status_period_ms = 100;
  int rc = -1;
  std::thread service([&] { rc = RunRewardService(c); });

  auto p = transport::Participant::Create(c.transport);
  transport::Writer<msg::TrajectorySegment> writer(p);
  transport::Reader<msg::LabelledSegment> labelled(p);
  transport::Reader<msg::ProcessStatus> status(p);
  ASSERT_TRUE(writer.WaitForReaders(1, std::chrono::seconds(20)));
  auto a = Segment(0, "h1-walk-v0", 145), odd = Segment(1, "h1-walk-v0", 10),
       unknown = Segment(2, "h1-juggle-v0", 10), b = Segment(4, "h1hand-crawl-v0", 7);
  for (auto* s : {&unknown, &odd, &a, &b}) ASSERT_TRUE(writer.Write(*s));

  std::vector<msg::LabelledSegment> got;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (got.size() < 2 && std::chrono::steady_clock::now() < deadline) {
    labelled.Take(got, std::chrono::milliseconds(200));
  }
  service.join();
  EXPECT_EQ(rc, 0);
  ASSERT_EQ(got.size(), 2u);
  for (const auto& l : got) {
    EXPECT_TRUE(l.actor_id() == 0 || l.actor_id() == 4);
    EXPECT_EQ(l.prior_version().to_string(), "tiny-test");
    ASSERT_EQ(l.reward().size(), l.n_steps());
    ASSERT_EQ(l.similar_joints().size(), l.n_steps());
    const float lambda = l.actor_id() == 4 ? 0.5f : 1.0f;  // crawl: lambda 0.5
    EXPECT_EQ(l.lambda(), lambda);
    EXPECT_EQ(l.expected_return(), 750.0f);
    for (size_t t = 0; t < l.n_steps(); ++t) {
      EXPECT_FLOAT_EQ(l.reward()[t], 0.25f + lambda * 0.75f * l.stab_reward()[t]);
    }
  }
  std::vector<msg::ProcessStatus> statuses;
  status.Take(statuses, std::chrono::milliseconds(2000));
  double unknown_rejected = 0;
  for (const auto& s : statuses) {
    for (const auto& m : s.metrics()) {
      if (m.name().to_string() == "rejected.unknown_task") unknown_rejected = m.value();
    }
  }
  EXPECT_EQ(unknown_rejected, 1.0);
}

// A labelling error (here an external denoiser that fails on one segment's windows) is counted
// and answered with R_S = 0; the other segments of the batch are labelled and the service runs on.
TEST(RewardService, ASegmentThatCannotBeLabelledIsAnsweredAndTheServiceRunsOn) {
  const auto dir = std::filesystem::temp_directory_path();
  const auto model = dir / "flam_service_tiny2.flamprior";
  WriteModelFile(model, testing::TinyPrior());
  torch::jit::Module poisoned("FailsOnFarPoses");
  poisoned.define(R"(
def forward(self, x_t: Tensor, t: Tensor, cond: Tensor) -> Tensor:
    assert bool(cond.abs().max() <= 1000.0), "poisoned window"
    return cond
)");
  poisoned.save((dir / "flam_poisoned.pt").string());
  RewardProcessConfig c;
  c.transport.domain = 96;
  c.transport.run = "reward_service_errors_" + std::to_string(getpid());
  c.reward.prior.model_file = model.string();
  c.reward.prior.torchscript = (dir / "flam_poisoned.pt").string();
  c.reward.batch_segments = 8;
  c.reward.take_timeout_ms = 500;  // the three segments go into one batch
  c.reward.status_period_ms = 100;
  int rc = -1;
  std::thread service([&] { rc = RunRewardService(c); });
  auto p = transport::Participant::Create(c.transport);
  transport::Writer<msg::TrajectorySegment> writer(p);
  transport::Reader<msg::LabelledSegment> labelled(p);
  transport::Reader<msg::ProcessStatus> status(p);
  ASSERT_TRUE(writer.WaitForReaders(1, std::chrono::seconds(20)));
  auto far = Segment(1, "h1-walk-v0", 20);
  far.pose()[5 * msg::kRobotPoseDim + msg::kPoseBasePos] = 5000.0f;  // finite, 5 km away
  for (auto s : {Segment(0, "h1-walk-v0", 20), far, Segment(2, "h1-walk-v0", 20)}) {
    ASSERT_TRUE(writer.Write(s));
  }
  std::vector<msg::LabelledSegment> got;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (got.size() < 3 && std::chrono::steady_clock::now() < deadline) {
    labelled.Take(got, std::chrono::milliseconds(200));
  }
  // The service runs on: its status reports the error while it keeps publishing.
  double errors = -1;
  const auto status_deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (errors < 1 && std::chrono::steady_clock::now() < status_deadline) {
    std::vector<msg::ProcessStatus> statuses;
    status.Take(statuses, std::chrono::milliseconds(200));
    for (const auto& s : statuses) {
      for (const auto& m : s.metrics()) {
        if (m.name().to_string() == "label_errors") errors = std::max(errors, m.value());
      }
    }
  }
  common::RequestShutdown();
  service.join();
  common::ResetShutdownForTesting();
  EXPECT_EQ(rc, 0);
  EXPECT_EQ(errors, 1.0);
  ASSERT_EQ(got.size(), 3u);
  for (const auto& l : got) {
    for (size_t t = 0; t < l.n_steps(); ++t) {
      if (l.actor_id() == 1) {
        EXPECT_EQ(l.stab_reward()[t], 0.0f);
        EXPECT_EQ(l.reward()[t], 0.25f);  // R = R_T
      }
    }
  }
}

}  // namespace
}  // namespace flam::reward_service
