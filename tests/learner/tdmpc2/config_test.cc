#include "learner/tdmpc2/config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace flam::learner {
namespace {

using ::testing::HasSubstr;

TEST(ConfigTest, TheDefaultsAreTheReferenceConfig) {
  // docs/tdmpc2.md §7 (tdmpc2/config.yaml).
  const TdMpc2Config c;
  EXPECT_EQ(c.model_size, "5");
  EXPECT_EQ(c.batch_size, 256);
  EXPECT_EQ(c.horizon, 3);
  EXPECT_DOUBLE_EQ(c.rho, 0.5);
  EXPECT_DOUBLE_EQ(c.consistency_coef, 20);
  EXPECT_DOUBLE_EQ(c.lr, 3e-4);
  EXPECT_DOUBLE_EQ(c.enc_lr_scale, 0.3);
  EXPECT_DOUBLE_EQ(c.grad_clip_norm, 20);
  EXPECT_DOUBLE_EQ(c.tau, 0.01);
  EXPECT_EQ(c.num_samples, 512);
  EXPECT_EQ(c.num_elites, 64);
  EXPECT_EQ(c.num_pi_trajs, 24);
  EXPECT_DOUBLE_EQ(c.temperature, 0.5);
  EXPECT_DOUBLE_EQ(c.entropy_coef, 1e-4);
  EXPECT_FALSE(c.episodic);
}

TEST(ConfigTest, ModelSizesResolveToTheReferenceTable) {
  TdMpc2Config c;
  // docs/tdmpc2.md §2.
  c.model_size = "1";
  ModelDims d = ResolveModelDims(c, 51, 19);
  EXPECT_EQ(d.enc_dim, 256);
  EXPECT_EQ(d.mlp_dim, 384);
  EXPECT_EQ(d.latent_dim, 128);
  EXPECT_EQ(d.num_q, 2);
  EXPECT_EQ(d.EncoderHidden(), std::vector<int>({256}));
  c.model_size = "48";
  d = ResolveModelDims(c, 51, 19);
  EXPECT_EQ(d.EncoderHidden(), std::vector<int>({1792, 1792, 1792}));
  EXPECT_EQ(d.latent_dim, 768);
  c.model_size = "317";
  d = ResolveModelDims(c, 51, 19);
  EXPECT_EQ(d.num_q, 8);
  EXPECT_EQ(d.latent_dim, 1376);
}

TEST(ConfigTest, ExplicitDimsOverrideTheSizeAndCustomNeedsThemAll) {
  TdMpc2Config c;
  c.mlp_dim = 64;
  EXPECT_EQ(ResolveModelDims(c, 5, 1).mlp_dim, 64);
  EXPECT_EQ(ResolveModelDims(c, 5, 1).latent_dim, 512);
  c.model_size = "custom";
  EXPECT_THAT([&] { ResolveModelDims(c, 5, 1); },
              ::testing::ThrowsMessage<common::ConfigError>(HasSubstr("enc_dim")));
  c.enc_dim = 32;
  c.latent_dim = 20;  // not a multiple of simnorm_dim 8
  c.num_enc_layers = 2;
  c.num_q = 2;
  EXPECT_THAT([&] { ResolveModelDims(c, 5, 1); },
              ::testing::ThrowsMessage<common::ConfigError>(HasSubstr("latent_dim")));
}

TEST(ConfigTest, DiscountHeuristicFollowsEpisodeLength) {
  const TdMpc2Config c;
  // docs/tdmpc2.md §4, the discount heuristic.
  EXPECT_NEAR(DiscountFor(c, 1000), 0.995, 1e-12);
  EXPECT_NEAR(DiscountFor(c, 500), 0.99, 1e-12);
  EXPECT_NEAR(DiscountFor(c, 100), 0.95, 1e-12);
  TdMpc2Config fixed;
  fixed.discount = 0.9;
  EXPECT_DOUBLE_EQ(DiscountFor(fixed, 1000), 0.9);
}

TEST(ConfigTest, LargeActionSpacesGetTwoMoreIterations) {
  const TdMpc2Config c;
  // docs/tdmpc2.md §6: 8 for h1hand (A = 61), 6 for h1 (A = 19).
  EXPECT_EQ(PlanningIterations(c, 61), 8);
  EXPECT_EQ(PlanningIterations(c, 19), 6);
  EXPECT_EQ(PlanningIterations(c, 20), 8);
}

TEST(ConfigTest, YamlUsesTheReferenceKeyNamesAndRejectsUnknownOnes) {
  TdMpc2Config c;
  common::LoadConfigFromString(c, "model_size: 1\nhorizon: 5\nnum_samples: 256\nmpc: false\n");
  EXPECT_EQ(c.model_size, "1");
  EXPECT_EQ(c.horizon, 5);
  EXPECT_EQ(c.num_samples, 256);
  EXPECT_FALSE(c.mpc);
  TdMpc2Config d;
  EXPECT_THAT([&] { common::LoadConfigFromString(d, "horizn: 5\n"); },
              ::testing::ThrowsMessage<common::ConfigError>(HasSubstr("horizn")));
  EXPECT_THAT([&] { common::LoadConfigFromString(d, "model_size: 7\n"); },
              ::testing::ThrowsMessage<common::ConfigError>(HasSubstr("model_size")));
}

TEST(ConfigTest, PlannerSettingsRejectMoreElitesThanSamples) {
  TdMpc2Config c;
  c.num_elites = 600;
  EXPECT_THAT([&] { ResolvePlannerSettings(c, 19, 1000); },
              ::testing::ThrowsMessage<common::ConfigError>(HasSubstr("num_elites")));
}

}  // namespace
}  // namespace flam::learner
