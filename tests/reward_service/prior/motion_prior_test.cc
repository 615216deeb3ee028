#include "reward_service/prior/motion_prior.h"

#include <gtest/gtest.h>
#include <torch/script.h>

#include <cstring>
#include <nlohmann/json.hpp>

#include "reward_service/mapping/robot_to_human.h"
#include "reward_service/motion/retarget.h"
#include "reward_service/prior/dataset.h"
#include "reward_service/reward/separation.h"
#include "reward_service/service/reward_config.h"
#include "tests/reward_service/test_util.h"
#include "tests/reward_service/tiny_prior.h"

namespace flam::reward_service {
namespace {

// A standing pose's features, repeated over the window.
std::vector<float> StandingWindow(const MotionPrior& prior, int copies) {
  BodyPose pose;
  pose.root = {0, 0, prior.skeleton().rest_positions()[kPelvis].z()};
  ProjectToRobotJoints(prior.skeleton(), pose);
  BodyState s;
  prior.skeleton().ForwardKinematics(pose, s);
  const int frames = prior.frames();
  std::vector<float> out(static_cast<size_t>(copies * frames * kFeatureDim));
  const Canonical c = CanonicalFrame(s);
  for (int i = 0; i < copies * frames; ++i) {
    EncodeFrame(s, c, std::span<float>(&out[static_cast<size_t>(i) * kFeatureDim], kFeatureDim));
  }
  return out;
}

TEST(MotionPrior, TheSameWindowAndSeedGiveTheSameReconstructionBitForBit) {
  auto prior = MotionPrior::FromData(testing::TinyPrior());
  const auto cond = StandingWindow(*prior, 2);
  std::vector<float> a(cond.size()), b(cond.size());
  const std::vector<uint64_t> seeds = {11, 12};
  prior->Reconstruct(cond, seeds, a);
  prior->Reconstruct(cond, seeds, b);
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(float)), 0);
  // Each window's noise comes from its own seed: same input, other seed, other sample.
  EXPECT_NE(std::memcmp(a.data(), a.data() + a.size() / 2, a.size() / 2 * sizeof(float)), 0);
}

TEST(MotionPrior, AnExternalTorchScriptDenoiserReplacesTheBuiltInOne) {
  const auto dir = std::filesystem::temp_directory_path();
  WriteModelFile(dir / "flam_tiny_ext.flamprior", testing::TinyPrior());
  torch::jit::Module copy("CopyCondition");
  copy.define(R"(
def forward(self, x_t: Tensor, t: Tensor, cond: Tensor) -> Tensor:
    return cond
)");
  copy.save((dir / "flam_copy.pt").string());
  PriorOptions options;
  options.model_file = (dir / "flam_tiny_ext.flamprior").string();
  options.torchscript = (dir / "flam_copy.pt").string();
  auto prior = MotionPrior::Load(options);
  EXPECT_NE(prior->version().find("+ts:flam_copy.pt"), std::string::npos);
  const auto cond = StandingWindow(*prior, 1);
  std::vector<float> out(cond.size());
  const std::vector<uint64_t> seeds = {1};
  prior->Reconstruct(cond, seeds, out);
  for (size_t i = 0; i < cond.size(); ++i) ASSERT_NEAR(out[i], cond[i], 1e-5);

  torch::jit::Module wrong("WrongShape");
  wrong.define(R"(
def forward(self, x_t: Tensor, t: Tensor, cond: Tensor) -> Tensor:
    return cond[:, :10]
)");
  wrong.save((dir / "flam_wrong.pt").string());
  options.torchscript = (dir / "flam_wrong.pt").string();
  try {
    MotionPrior::Load(options);  // checked at start-up, not at the first segment
    FAIL();
  } catch (const ModelFileError& e) {
    EXPECT_NE(std::string(e.what()).find("contract"), std::string::npos) << e.what();
  }
  options.torchscript = (dir / "flam_missing.pt").string();
  EXPECT_THROW(MotionPrior::Load(options), ModelFileError);
}

// On held-out human clips (never trained on), per motion type and pooled: clean frames are
// rewarded (>= 95%) and F_S separates them from the same frames with twisted legs, a tipped body or
// shaken joints (AUROC >= 0.97), with the service's sampling and the default distance
// (docs/reward.md, "Measuring the reward").
TEST(MotionPrior, TheDefaultPriorSeparatesStableFromUnstableMotionOnHeldOutClips) {
  FLAM_REQUIRE_SHARED(shared);
  SetTorchThreads(1);
  PriorOptions options;
  options.sample_steps = kServiceSampleSteps;
  auto prior = MotionPrior::Load(options);
  const auto training = nlohmann::json::parse(prior->data().training_json);
  ASSERT_TRUE(training.contains("heldout_clips"));
  std::vector<Clip> clips;
  const CorpusConfig corpus;
  for (const auto& name : training["heldout_clips"]) {
    const auto stem = shared / "mocap" / name.get<std::string>();
    for (const char* ext : {".bvh", ".amc"}) {
      auto path = stem;
      path += ext;
      if (!std::filesystem::exists(path)) continue;
      clips.push_back(LoadClip(path, prior->skeleton()));
      for (auto& f : clips.back().frames) ProjectToRobotJoints(prior->skeleton(), f);
      clips.back().motion_type = HeldoutType(corpus, clips.back().trial);
    }
  }
  ASSERT_GE(clips.size(), 10u);
  WindowScorer scorer(*prior, RewardConfig{});
  const SeparationResult r = EvaluateSeparation(scorer, clips, 12, 2024);
  std::cout << "separation on held-out clips: " << r.ToJson() << "\n";
  EXPECT_GE(r.pooled.clean_rewarded, 0.95);
  EXPECT_GE(r.pooled.auroc_all, 0.97);
  for (const char* type : {"walk", "run", "sit", "reach"}) {
    ASSERT_TRUE(r.by_type.count(type)) << type;
    EXPECT_GE(r.by_type.at(type).clean_rewarded, 0.95) << type;
    EXPECT_GE(r.by_type.at(type).auroc_all, 0.97) << type;
  }
}

TEST(MotionPrior, SdeditStartsFromTheNoisedConditionAndStaysDeterministic) {
  SetTorchThreads(1);  // as every labelling worker
  const auto data = testing::TinyPrior();
  auto prior = MotionPrior::FromData(data, 3, 10);
  EXPECT_EQ(prior->start_step(), 10);
  const auto cond = StandingWindow(*prior, 1);
  std::vector<float> a(cond.size()), b(cond.size());
  const std::vector<uint64_t> seeds = {5};
  prior->Reconstruct(cond, seeds, a);
  prior->Reconstruct(cond, seeds, b);
  EXPECT_EQ(a, b);
  EXPECT_THROW(MotionPrior::FromData(data, 3, data.diffusion.train_steps), ModelFileError);
}

}  // namespace
}  // namespace flam::reward_service
