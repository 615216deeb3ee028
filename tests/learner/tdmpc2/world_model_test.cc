#include "learner/tdmpc2/world_model.h"

#include <ATen/CPUGeneratorImpl.h>
#include <gtest/gtest.h>

#include <cmath>

#include "learner/tdmpc2/mish_kernel.h"

namespace flam::learner {
namespace {

ModelDims Dims(const std::string& size, int obs, int act) {
  TdMpc2Config c;
  c.model_size = size;
  return ResolveModelDims(c, obs, act);
}

int64_t Count(const Mlp& m) {
  std::vector<torch::Tensor> p;
  m.AppendParameters(p);
  int64_t n = 0;
  for (const auto& t : p) n += t.numel();
  return n;
}

struct SizeCase {
  const char* size;
  int64_t h1hand;  // obs 151, action 61
  int64_t h1;      // obs 51, action 19
};

TEST(WorldModelTest, LearnableParameterCountsMatchTheReferenceForEverySize) {
  // docs/tdmpc2.md §2 (learnable parameters, no task embedding). Counted on the meta device,
  // where no memory is allocated.
  const SizeCase cases[] = {{"1", 1'373'993, 1'251'541},
                            {"5", 5'246'680, 5'027'460},
                            {"19", 18'699'480, 18'209'924},
                            {"48", 48'323'032, 47'466'372},
                            {"317", 315'819'079, 313'345'011}};
  for (const auto& c : cases) {
    EXPECT_EQ(WorldModel(Dims(c.size, 151, 61), torch::kMeta).NumParameters(), c.h1hand) << c.size;
    EXPECT_EQ(WorldModel(Dims(c.size, 51, 19), torch::kMeta).NumParameters(), c.h1) << c.size;
  }
}

TEST(WorldModelTest, ComponentCountsOfThe5MModelMatchTheReferenceBreakdown) {
  // docs/tdmpc2.md §2: the 5M model on h1hand, per network.
  const WorldModel m(Dims("5", 151, 61), torch::kMeta);
  EXPECT_EQ(Count(m.encoder()), 172'032);
  EXPECT_EQ(Count(m.dynamics()), 822'272);
  EXPECT_EQ(Count(m.reward()), 610'405);
  EXPECT_EQ(Count(m.pi()), 589'946);
  ASSERT_EQ(m.qs().size(), 5u);
  for (const auto& q : m.qs()) EXPECT_EQ(Count(q), 610'405);
}

TEST(WorldModelTest, InitialisationZeroesRewardAndQOutputsAndUsesStd002Elsewhere) {
  WorldModel m(Dims("5", 51, 19), torch::kCPU);
  at::Generator gen = at::make_generator<at::CPUGeneratorImpl>(3);
  m.Initialize(gen);
  std::vector<torch::Tensor> reward;
  m.reward().AppendParameters(reward);
  // Output layer weight of the reward head (last two tensors: weight, bias).
  EXPECT_EQ(reward[reward.size() - 2].abs().max().item<float>(), 0.0f);
  std::vector<torch::Tensor> q;
  m.qs()[3].AppendParameters(q);
  EXPECT_EQ(q[q.size() - 2].abs().max().item<float>(), 0.0f);
  const torch::Tensor w = m.dynamics().first().weight;
  EXPECT_NEAR(w.std().item<double>(), 0.02, 0.0005);
  EXPECT_EQ(m.dynamics().first().bias.abs().max().item<float>(), 0.0f);
  EXPECT_EQ(m.dynamics().first().ln_weight.min().item<float>(), 1.0f);
  // With zero output weights every Q head gives uniform logits, which decode to 0 (up to the
  // float rounding of sum(bins) / 101).
  const torch::Tensor za = torch::randn({4, 512 + 19});
  EXPECT_NEAR(m.codec().Decode(m.qs()[0].Forward(za)).abs().max().item<float>(), 0.0f, 1e-6);
}

TEST(DiscreteRegressionTest, SymlogAndSymexpMatchHandValues) {
  const torch::Tensor x = torch::tensor({-3.0f, 0.0f, 1.0f, 100.0f});
  const torch::Tensor s = Symlog(x);
  EXPECT_NEAR(s[0].item<float>(), -std::log(4.0), 1e-6);
  EXPECT_EQ(s[1].item<float>(), 0.0f);
  EXPECT_NEAR(s[2].item<float>(), std::log(2.0), 1e-6);
  EXPECT_NEAR(s[3].item<float>(), std::log(101.0), 1e-5);
  EXPECT_TRUE(torch::allclose(Symexp(s), x, 1e-5, 1e-5));
}

TEST(DiscreteRegressionTest, TwoHotSplitsMassBetweenNeighbouringBins) {
  const ModelDims d = Dims("5", 1, 1);  // 101 bins in [-10, 10], bin size 0.2
  const TwoHotCodec codec(d, torch::kFloat32);
  // symlog(x) = 0.3 -> position (0.3 + 10) / 0.2 = 51.5 -> bins 51 and 52, half each.
  const float x_half = static_cast<float>(std::exp(0.3) - 1);
  // symlog = -1.1 -> 44.5; symlog = 0 -> exactly bin 50; 1e6 clamps to vmax -> bin 100.
  const float x_neg = static_cast<float>(-(std::exp(1.1) - 1));
  const torch::Tensor enc = codec.Encode(torch::tensor({x_half, x_neg, 0.0f, 1e6f}).unsqueeze(1));
  ASSERT_EQ(enc.sizes(), (c10::IntArrayRef{4, 101}));
  EXPECT_NEAR(enc[0][51].item<float>(), 0.5, 1e-4);
  EXPECT_NEAR(enc[0][52].item<float>(), 0.5, 1e-4);
  EXPECT_NEAR(enc[1][44].item<float>(), 0.5, 1e-4);
  EXPECT_NEAR(enc[1][45].item<float>(), 0.5, 1e-4);
  EXPECT_NEAR(enc[2][50].item<float>(), 1.0, 1e-6);
  EXPECT_NEAR(enc[3][100].item<float>(), 1.0, 1e-6);
  EXPECT_TRUE(torch::allclose(enc.sum(1), torch::ones({4})));
}

TEST(DiscreteRegressionTest, SoftCrossEntropyAndDecodingMatchHandValues) {
  const ModelDims d = Dims("5", 1, 1);
  const TwoHotCodec codec(d, torch::kFloat32);
  // Uniform logits: CE = log(101) for any target; the decoded value is symexp(0) = 0.
  const torch::Tensor zeros = torch::zeros({1, 101});
  EXPECT_NEAR(codec.SoftCrossEntropy(zeros, torch::tensor({{2.5f}})).item<float>(), std::log(101.0),
              1e-5);
  EXPECT_NEAR(codec.Decode(zeros).item<float>(), 0.0, 1e-6);
  // A spike of 10 on bin 50 (value 0) and target 0: CE = log(e^10 + 100) - 10 = log1p(100 e^-10).
  torch::Tensor spike = torch::zeros({1, 101});
  spike[0][50] = 10.0f;
  EXPECT_NEAR(codec.SoftCrossEntropy(spike, torch::tensor({{0.0f}})).item<float>(),
              std::log1p(100 * std::exp(-10.0)), 1e-6);
  // A near one-hot on bin 60 (symlog value 2) decodes to e^2 - 1.
  torch::Tensor peak = torch::zeros({1, 101});
  peak[0][60] = 100.0f;
  EXPECT_NEAR(codec.Decode(peak).item<float>(), std::exp(2.0) - 1, 1e-4);
  // Decoding the log of a two-hot gives back the encoded scalar.
  const float x = static_cast<float>(std::exp(0.3) - 1);
  const torch::Tensor logits = torch::log(codec.Encode(torch::tensor({{x}})) + 1e-30);
  EXPECT_NEAR(codec.Decode(logits).item<float>(), x, 1e-5);
}

TEST(MishTest, OneExpKernelsMatchTheDefinitionAndItsGradient) {
  // mish(x) = x tanh(softplus(x)) (layers.py: nn.Mish), over the range activations take.
  const torch::Tensor x = torch::linspace(-30, 30, 6001, torch::kFloat64);
  const torch::Tensor ref = x * torch::tanh(torch::log1p(torch::exp(x)));
  const torch::Tensor ref_grad =
      torch::tanh(torch::log1p(torch::exp(x))) +
      x * torch::sigmoid(x) * (1 - torch::tanh(torch::log1p(torch::exp(x))).square());
  const torch::Tensor xc = x.to(torch::kFloat32).contiguous();
  std::vector<float> in(xc.numel()), y(xc.numel()), g(xc.numel(), 1.0f), dx(xc.numel());
  std::copy_n(xc.data_ptr<float>(), in.size(), in.begin());
  MishForward(in.data(), y.data(), static_cast<int64_t>(in.size()));
  MishBackward(in.data(), g.data(), dx.data(), static_cast<int64_t>(in.size()));
  double worst = 0, worst_grad = 0;
  for (size_t i = 0; i < in.size(); ++i) {
    const double r = ref[i].item<double>();
    const double rg = ref_grad[i].item<double>();
    worst = std::max(worst, std::abs(y[i] - r) / std::max(1.0, std::abs(r)));
    worst_grad = std::max(worst_grad, std::abs(dx[i] - rg) / std::max(1.0, std::abs(rg)));
  }
  // float32 evaluation: a few ulp, relative to max(1, |value|).
  EXPECT_LT(worst, 1e-6);
  EXPECT_LT(worst_grad, 1e-6);
}

TEST(SimNormTest, EveryGroupOfEightIsASimplex) {
  const torch::Tensor x = torch::randn({3, 64}) * 5;
  const torch::Tensor y = SimNorm(x, 8);
  const torch::Tensor sums = y.view({3, 8, 8}).sum(-1);
  EXPECT_TRUE(torch::allclose(sums, torch::ones({3, 8}), 1e-6, 1e-6));
  EXPECT_GT(y.min().item<float>(), 0.0f);
  EXPECT_TRUE(torch::allclose(SimNorm(torch::zeros({1, 16}), 8), torch::full({1, 16}, 0.125)));
}

TEST(PolicyPriorTest, SampleLogStdAndBothEntropyVersionsMatchHandValues) {
  ModelDims d = Dims("5", 1, 2);  // A = 2, log_std in [-10, 2]
  // Raw head (mu_1, mu_2, raw_1, raw_2) and noise chosen by hand.
  const double mu[2] = {0.5, -0.2}, raw[2] = {0.0, 1.0}, eps[2] = {1.0, -0.5};
  const torch::Tensor head = torch::tensor({0.5f, -0.2f, 0.0f, 1.0f}).unsqueeze(0);
  const torch::Tensor e = torch::tensor({1.0f, -0.5f}).unsqueeze(0);
  double residual_sum = 0, squash = 0, action[2], log_std[2];
  for (int i = 0; i < 2; ++i) {
    log_std[i] = -10 + 0.5 * 12 * (std::tanh(raw[i]) + 1);
    action[i] = std::tanh(mu[i] + eps[i] * std::exp(log_std[i]));
    residual_sum += -0.5 * eps[i] * eps[i] - log_std[i];
    squash += std::log(1 - action[i] * action[i] + 1e-6);
  }
  const double half_log_2pi = 0.5 * std::log(2 * M_PI);
  const double g = residual_sum - 2 * half_log_2pi;
  const double log_prob = g - squash;
  // Current: -log_prob * (A g) / (log_prob + 1e-8); paper-era: -(A (sum residual - c) - squash).
  const double current = -log_prob * (2 * g) / (log_prob + 1e-8);
  const double paper = -((residual_sum - half_log_2pi) * 2 - squash);

  const PolicySample s = PolicyFromHead(head, e, d, EntropyVersion::kCurrent);
  EXPECT_NEAR(s.log_std[0][0].item<float>(), log_std[0], 1e-5);
  EXPECT_NEAR(s.log_std[0][1].item<float>(), log_std[1], 1e-5);
  EXPECT_NEAR(s.action[0][0].item<float>(), action[0], 1e-6);
  EXPECT_NEAR(s.action[0][1].item<float>(), action[1], 1e-6);
  EXPECT_NEAR(s.mean[0][0].item<float>(), std::tanh(0.5), 1e-6);
  EXPECT_NEAR(s.entropy.item<float>(), -log_prob, 1e-4);
  EXPECT_NEAR(s.entropy_bonus.item<float>(), current, 1e-4);
  const PolicySample p = PolicyFromHead(head, e, d, EntropyVersion::kPaper);
  EXPECT_NEAR(p.entropy_bonus.item<float>(), paper, 1e-4);
  EXPECT_GT(std::abs(current - paper), 1.0);  // the versions really differ
  EXPECT_TRUE(torch::allclose(PolicyAction(head, e, d), s.action));
}

TEST(RunningScaleTest, LerpsTowardsTheInterPercentileRangeOfAKnownBatch) {
  RunningScale scale(0.01, torch::kFloat32);
  // q = 0..99: p5 at position 4.95 -> 4.95, p95 at 94.05 -> 94.05, range 89.1 (scale.py).
  scale.Update(torch::arange(100, torch::kFloat32).flip(0).unsqueeze(1));
  EXPECT_NEAR(scale.value().item<float>(), 1 + 0.01 * (89.1 - 1), 1e-5);
  // A constant batch has range 0, clamped to 1.
  const float before = scale.value().item<float>();
  scale.Update(torch::full({8, 1}, 3.0f));
  EXPECT_NEAR(scale.value().item<float>(), before + 0.01 * (1 - before), 1e-6);
}

}  // namespace
}  // namespace flam::learner
