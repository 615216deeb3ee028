#include "learner/tdmpc2/agent.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "learner/tdmpc2/runtime.h"

namespace flam::learner {
namespace {

using ::testing::HasSubstr;

constexpr int kObs = 4;
constexpr int kAct = 2;
constexpr int kH = 3;
constexpr int kB = 8;

TdMpc2Config TinyConfig() {
  TdMpc2Config c;
  SetCustomModel(c, /*enc_dim=*/16, /*mlp_dim=*/32, /*latent_dim=*/16, /*num_q=*/2);
  c.batch_size = kB;
  c.horizon = kH;
  c.num_samples = 32;
  c.num_elites = 4;
  c.num_pi_trajs = 4;
  c.iterations = 2;
  c.threads = 1;
  return c;
}

std::filesystem::path TempPath(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         (name + "_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + ".pt");
}

Batch RandomBatch(uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> normal;
  std::uniform_real_distribution<float> uniform(-1, 1);
  Batch b;
  b.Resize(kH, kB, kObs, kAct);
  for (auto& x : b.obs) x = normal(rng);
  for (auto& x : b.action) x = uniform(rng);
  for (auto& x : b.reward) x = 2 * normal(rng);
  for (auto& x : b.terminated) x = 0;
  return b;
}

// Named tensors of an export (the test's own view of the weights).
std::map<std::string, torch::Tensor> Tensors(const ExportedPolicy& w) {
  const ModelSpec spec = ParseModelSpec(w.model_spec);
  std::map<std::string, torch::Tensor> out;
  size_t offset = 0;
  for (size_t i = 0; i < spec.tensor_names.size(); ++i) {
    out[spec.tensor_names[i]] =
        torch::from_blob(const_cast<float*>(w.data.data() + offset), spec.tensor_shapes[i]).clone();
    offset += w.tensor_numel[i];
  }
  return out;
}

ExportedPolicy WithTensors(ExportedPolicy w, const std::map<std::string, torch::Tensor>& t) {
  const ModelSpec spec = ParseModelSpec(w.model_spec);
  size_t offset = 0;
  for (size_t i = 0; i < spec.tensor_names.size(); ++i) {
    const torch::Tensor& x = t.at(spec.tensor_names[i]).contiguous();
    std::copy_n(x.data_ptr<float>(), x.numel(), w.data.begin() + offset);
    offset += x.numel();
  }
  return w;
}

// --- An independent forward pass, written from docs/tdmpc2.md §1 with elementary torch ops. ----

struct Net {
  std::map<std::string, torch::Tensor> p;
  torch::Tensor Lin(const torch::Tensor& x, const std::string& k) const {
    return x.matmul(p.at(k + ".weight").t()) + p.at(k + ".bias");
  }
  static torch::Tensor Ln(const torch::Tensor& x, const torch::Tensor& g, const torch::Tensor& b) {
    const torch::Tensor mu = x.mean(-1, true);
    const torch::Tensor var = (x - mu).square().mean(-1, true);
    return (x - mu) / torch::sqrt(var + 1e-5) * g + b;
  }
  static torch::Tensor Mish(const torch::Tensor& x) {
    return x * torch::tanh(torch::log1p(torch::exp(x)));
  }
  static torch::Tensor SimplexNorm(const torch::Tensor& x) {
    std::vector<int64_t> s = x.sizes().vec();
    s.back() /= 8;
    s.push_back(8);
    const torch::Tensor e = torch::exp(x.view(s));
    return (e / e.sum(-1, true)).view(x.sizes());
  }
  // layers: number of Linear layers; simnorm: the output layer is LN + SimNorm.
  torch::Tensor Mlp(const std::string& name, torch::Tensor h, int layers, bool simnorm) const {
    for (int i = 0; i < layers; ++i) {
      const std::string k = name + "." + std::to_string(i);
      h = Lin(h, k);
      if (i + 1 < layers) {
        h = Mish(Ln(h, p.at(k + ".ln.weight"), p.at(k + ".ln.bias")));
      } else if (simnorm) {
        h = SimplexNorm(Ln(h, p.at(k + ".ln.weight"), p.at(k + ".ln.bias")));
      }
    }
    return h;
  }
  torch::Tensor Enc(const torch::Tensor& o) const { return Mlp("encoder", o, 2, true); }
  torch::Tensor Dyn(const torch::Tensor& z, const torch::Tensor& a) const {
    return Mlp("dynamics", torch::cat({z, a}, -1), 3, true);
  }
  torch::Tensor Rew(const torch::Tensor& z, const torch::Tensor& a) const {
    return Mlp("reward", torch::cat({z, a}, -1), 3, false);
  }
  torch::Tensor Q(int k, const torch::Tensor& z, const torch::Tensor& a) const {
    return Mlp("q" + std::to_string(k), torch::cat({z, a}, -1), 3, false);
  }
  torch::Tensor PiMean(const torch::Tensor& z) const {
    return torch::tanh(Mlp("pi", z, 3, false).narrow(-1, 0, kAct));
  }
};

// two_hot over 101 bins in [-10, 10] of symlog(x), element by element.
torch::Tensor TwoHotByHand(const torch::Tensor& x) {
  const torch::Tensor flat = x.detach().flatten().contiguous();
  torch::Tensor out = torch::zeros({flat.numel(), 101});
  for (int64_t i = 0; i < flat.numel(); ++i) {
    const double v = flat[i].item<double>();
    double s = (v > 0 ? 1 : -1) * std::log(1 + std::abs(v));
    s = std::clamp(s, -10.0, 10.0);
    const double pos = (s + 10) / 0.2;
    const int k = static_cast<int>(std::floor(pos));
    out[i][k] = 1 - (pos - k);
    out[i][(k + 1) % 101] = pos - k;
  }
  std::vector<int64_t> shape = x.sizes().vec();
  shape.back() = 101;
  return out.view(shape);
}
torch::Tensor CrossEntropy(const torch::Tensor& logits, const torch::Tensor& x) {
  const torch::Tensor log_p = logits - torch::logsumexp(logits, -1, true);
  return -(TwoHotByHand(x) * log_p).sum(-1, true);
}
torch::Tensor Decode(const torch::Tensor& logits) {
  const torch::Tensor p = torch::softmax(logits, -1);
  const torch::Tensor s = (p * torch::linspace(-10, 10, 101)).sum(-1, true);
  return torch::sign(s) * (torch::exp(torch::abs(s)) - 1);
}

TEST(AgentTest, LearnableParameterCountsOfThe5MModelMatchTheReference) {
  TdMpc2Config c;  // model_size 5
  c.threads = 1;
  // docs/tdmpc2.md §2: 5,246,680 (obs 151, action 61) and 5,027,460 (obs 51, action 19).
  EXPECT_EQ(Agent(c, {151, 61, 1000}, 1).num_parameters(), 5'246'680);
  EXPECT_EQ(Agent(c, {51, 19, 1000}, 1).num_parameters(), 5'027'460);
}

TEST(AgentTest, OneUpdateGivesTheLossesComputedIndependentlyFromTheFormulas) {
  TdMpc2Config c = TinyConfig();
  // Deterministic by construction: no dropout, both heads of num_q = 2 are always the pair, a
  // fixed discount, no entropy term, and a policy std of exp(-10) (raw log-std pinned below).
  c.dropout = 0;
  c.entropy_coef = 0;
  c.discount = 0.9;
  Agent agent(c, {kObs, kAct, 100}, 3);
  std::map<std::string, torch::Tensor> w = Tensors(agent.ExportPolicy());
  torch::manual_seed(17);
  for (auto& [name, t] : w)
    t = torch::randn(t.sizes()) * 0.3 + (name.find("ln.weight") != std::string::npos ? 1 : 0);
  torch::Tensor& pi_w = w.at("pi.2.weight");
  torch::Tensor& pi_b = w.at("pi.2.bias");
  pi_w.narrow(0, kAct, kAct).zero_();
  pi_b.narrow(0, kAct, kAct).fill_(-50);  // tanh(-50) = -1 -> log_std = log_std_min = -10
  agent.LoadPolicyWeights(WithTensors(agent.ExportPolicy(), w));

  const Batch batch = RandomBatch(5);
  const UpdateStats s = agent.Update(batch);
  ASSERT_EQ(s.status, UpdateStatus::kApplied);

  Net net;
  for (auto& [name, t] : w) net.p[name] = t.clone().set_requires_grad(true);
  const torch::Tensor obs =
      torch::from_blob(const_cast<float*>(batch.obs.data()), {kH + 1, kB, kObs});
  const torch::Tensor act =
      torch::from_blob(const_cast<float*>(batch.action.data()), {kH, kB, kAct});
  const torch::Tensor rew = torch::from_blob(const_cast<float*>(batch.reward.data()), {kH, kB, 1});
  const double gamma = 0.9, rho = 0.5;

  torch::Tensor next_z, td;
  {
    torch::NoGradGuard no_grad;
    next_z = net.Enc(obs.narrow(0, 1, kH));
    const torch::Tensor a = net.PiMean(next_z);
    // Targets start as copies of the Qs (LoadPolicyWeights); min of the two heads.
    td = rew + gamma * torch::min(Decode(net.Q(0, next_z, a)), Decode(net.Q(1, next_z, a)));
  }
  std::vector<torch::Tensor> zs{net.Enc(obs[0])};
  torch::Tensor consistency = torch::zeros({});
  torch::Tensor reward_loss = torch::zeros({});
  torch::Tensor value_loss = torch::zeros({});
  for (int t = 0; t < kH; ++t) {
    const double w_t = std::pow(rho, t);
    const torch::Tensor z = zs.back();
    reward_loss = reward_loss + w_t * CrossEntropy(net.Rew(z, act[t]), rew[t]).mean();
    for (int k = 0; k < 2; ++k) {
      value_loss = value_loss + w_t * CrossEntropy(net.Q(k, z, act[t]), td[t]).mean();
    }
    zs.push_back(net.Dyn(z, act[t]));
    consistency = consistency + w_t * (zs.back() - next_z[t]).square().mean();
  }
  consistency = consistency / kH;
  reward_loss = reward_loss / kH;
  value_loss = value_loss / (kH * 2);
  const torch::Tensor total = 20 * consistency + 0.1 * reward_loss + 0.1 * value_loss;

  // Tolerance 1e-4 relative: float32 sums in another order; the value loss also sees the policy
  // noise exp(-10) * eps ~ 1e-4 in the target's actions (1e-3).
  EXPECT_NEAR(s.consistency_loss, consistency.item<double>(), 1e-4 * consistency.item<double>());
  EXPECT_NEAR(s.reward_loss, reward_loss.item<double>(), 1e-4 * reward_loss.item<double>());
  EXPECT_NEAR(s.value_loss, value_loss.item<double>(), 1e-3 * value_loss.item<double>());
  EXPECT_NEAR(s.total_loss, total.item<double>(), 1e-3 * total.item<double>());

  // Gradient norm over encoder, dynamics, reward and Qs, then clipping at 20 and Adam's first step
  // (lr 3e-4, encoder 0.3x): each weight moves by lr * g / (|g| + 1e-8).
  total.backward();
  double sq = 0;
  for (auto& [name, t] : net.p) {
    if (name.rfind("pi.", 0) != 0 && t.grad().defined())
      sq += t.grad().square().sum().item<double>();
  }
  const double norm = std::sqrt(sq);
  EXPECT_NEAR(s.grad_norm, norm, 1e-3 * norm);
  const double clip = std::min(1.0, 20.0 / (norm + 1e-6));
  std::map<std::string, torch::Tensor> stepped;
  for (auto& [name, t] : net.p) {
    if (name.rfind("pi.", 0) == 0) continue;
    const double lr = name.rfind("encoder.", 0) == 0 ? 3e-4 * 0.3 : 3e-4;
    const torch::Tensor g = t.grad() * clip;
    stepped[name] = (t - lr * g / (g.abs() + 1e-8)).detach();
  }
  const std::map<std::string, torch::Tensor> after = Tensors(agent.ExportPolicy());
  // The encoder moves 0.3x as far as the rest (enc_lr_scale); compare the largest steps.
  const double enc_step =
      (after.at("encoder.0.weight") - w.at("encoder.0.weight")).abs().max().item<double>();
  const double dyn_step =
      (after.at("dynamics.0.weight") - w.at("dynamics.0.weight")).abs().max().item<double>();
  EXPECT_NEAR(enc_step, 0.3 * 3e-4, 1e-6);
  EXPECT_NEAR(dyn_step, 3e-4, 1e-6);

  // Policy loss on the detached latents with the stepped Qs: -mean_t rho^t mean_B Q / S, Q the
  // average of the two heads at a = tanh(mu), S the running scale after its first update.
  torch::NoGradGuard no_grad;
  Net stepped_net{stepped};
  for (auto& [name, t] : net.p) {
    if (name.rfind("pi.", 0) == 0) stepped_net.p[name] = t.detach();
  }
  double pi_loss = 0;
  torch::Tensor q0;
  double scale = 1;
  std::vector<torch::Tensor> qs;
  for (int t = 0; t <= kH; ++t) {
    const torch::Tensor z = zs[t].detach();
    const torch::Tensor a = stepped_net.PiMean(z);
    qs.push_back((Decode(stepped_net.Q(0, z, a)) + Decode(stepped_net.Q(1, z, a))) / 2);
  }
  std::vector<float> first(kB);
  for (int i = 0; i < kB; ++i) first[i] = qs[0][i][0].item<float>();
  std::sort(first.begin(), first.end());
  auto percentile = [&](double p) {
    const double pos = p * (kB - 1) / 100;
    const int lo = static_cast<int>(std::floor(pos));
    const int hi = std::min(lo + 1, kB - 1);
    return first[lo] * (1 - (pos - lo)) + first[hi] * (pos - lo);
  };
  scale = 1 + 0.01 * (std::max(percentile(95) - percentile(5), 1.0) - 1);
  for (int t = 0; t <= kH; ++t)
    pi_loss += std::pow(rho, t) * -(qs[t] / scale).mean().item<double>();
  pi_loss /= kH + 1;
  EXPECT_NEAR(s.pi_scale, scale, 1e-5);
  EXPECT_NEAR(s.pi_loss, pi_loss, 1e-3 * std::abs(pi_loss) + 1e-6);
}

TEST(AgentTest, SavingsDoNotChangeTheUpdates) {
  TdMpc2Config fast = TinyConfig();  // dropout 0.01 and the entropy term on
  fast.eval_sampled_q_only = fast.share_first_layer = fast.encode_once = true;
  TdMpc2Config full = fast;
  full.eval_sampled_q_only = false;
  full.share_first_layer = false;
  full.encode_once = false;
  fast.num_q = full.num_q = 5;
  Agent a(fast, {kObs, kAct, 100}, 8), b(full, {kObs, kAct, 100}, 8);
  for (int i = 0; i < 3; ++i) {
    const Batch batch = RandomBatch(100 + i);
    const UpdateStats sa = a.Update(batch);
    const UpdateStats sb = b.Update(batch);
    EXPECT_NEAR(sa.total_loss, sb.total_loss, 1e-5 * std::abs(sb.total_loss)) << i;
    EXPECT_NEAR(sa.value_loss, sb.value_loss, 1e-5 * std::abs(sb.value_loss)) << i;
    EXPECT_NEAR(sa.pi_loss, sb.pi_loss, 1e-5 * std::abs(sb.pi_loss) + 1e-7) << i;
    EXPECT_NEAR(sa.grad_norm, sb.grad_norm, 1e-4 * sb.grad_norm) << i;
  }
  const auto wa = Tensors(a.ExportPolicy());
  const auto wb = Tensors(b.ExportPolicy());
  for (const auto& [name, t] : wa) {
    EXPECT_TRUE(torch::allclose(t, wb.at(name), 1e-4, 2e-6)) << name;
  }
  std::vector<float> obs = {0.1f, 0.2f, 0.3f, 0.4f}, xa(kAct), xb(kAct);
  a.Act(obs, true, true, xa);
  b.Act(obs, true, true, xb);
  EXPECT_NEAR(xa[0], xb[0], 1e-4);
}

// Finite values that overflow inside the networks (a hostile sample past the transport's limits,
// transport.limits raised) are guarded as NaN is: the update is skipped and counted, and the
// weights stay finite and as they were.
TEST(AgentTest, HugeFiniteValuesThatOverflowSkipTheUpdateAndKeepTheWeights) {
  Agent agent(TinyConfig(), {kObs, kAct, 100}, 4);
  const ExportedPolicy before = agent.ExportPolicy();
  Batch obs = RandomBatch(6);
  obs.obs[13] = 1e30f;
  EXPECT_EQ(agent.Update(obs).status, UpdateStatus::kSkippedNonFinite);
  EXPECT_EQ(agent.skipped_updates(), 1);
  EXPECT_EQ(agent.ExportPolicy().data, before.data);
  // A reward near FLT_MAX does not overflow: the two-hot targets live in symlog space, clipped to
  // the bins, so the update applies and the weights stay finite.
  Batch reward = RandomBatch(6);
  reward.reward[2] = 3e38f;
  EXPECT_EQ(agent.Update(reward).status, UpdateStatus::kApplied);
  EXPECT_EQ(agent.Update(RandomBatch(6)).status, UpdateStatus::kApplied);
  for (float w : agent.ExportPolicy().data) ASSERT_TRUE(std::isfinite(w));
}

TEST(AgentTest, ANanInTheBatchSkipsTheUpdateCountsItAndKeepsTheWeights) {
  Agent agent(TinyConfig(), {kObs, kAct, 100}, 4);
  const ExportedPolicy before = agent.ExportPolicy();
  Batch batch = RandomBatch(6);
  batch.obs[13] = std::nanf("");
  EXPECT_EQ(agent.Update(batch).status, UpdateStatus::kSkippedNonFinite);
  batch = RandomBatch(6);
  batch.reward[2] = INFINITY;
  EXPECT_EQ(agent.Update(batch).status, UpdateStatus::kSkippedNonFinite);
  EXPECT_EQ(agent.skipped_updates(), 2);
  EXPECT_EQ(agent.num_updates(), 0);
  EXPECT_EQ(agent.ExportPolicy().data, before.data);
  EXPECT_EQ(agent.Update(RandomBatch(6)).status, UpdateStatus::kApplied);
  EXPECT_EQ(agent.num_updates(), 1);
  EXPECT_NE(agent.ExportPolicy().data, before.data);
}

TEST(AgentTest, WrongSizesAreClearErrors) {
  Agent agent(TinyConfig(), {kObs, kAct, 100}, 4);
  std::vector<float> action(kAct);
  EXPECT_THAT([&] { agent.Act(std::vector<float>(kObs + 1), true, true, action); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("obs_dim 4")));
  std::vector<float> short_action(1);
  EXPECT_THAT([&] { agent.Act(std::vector<float>(kObs), true, true, short_action); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("action")));
  Batch b = RandomBatch(1);
  b.obs_dim = kObs + 1;
  EXPECT_THAT([&] { agent.Update(b); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("obs_dim")));
}

TEST(AgentTest, ResumingFromACheckpointGivesTheSameNextUpdateAsNotStopping) {
  ReplayBuffer buffer(kObs, kAct, 1000, kH);
  std::mt19937_64 rng(2);
  std::normal_distribution<float> normal;
  for (int e = 0; e < 4; ++e) {
    std::vector<float> obs(21 * kObs), act(20 * kAct), rew(20);
    for (auto& x : obs) x = normal(rng);
    for (auto& x : act) x = std::tanh(normal(rng));
    for (auto& x : rew) x = normal(rng);
    buffer.AddEpisode({0, 0, static_cast<uint64_t>(e)}, obs, act, rew, e == 2, e != 2);
  }
  const auto path = TempPath("flam_agent_resume");
  TdMpc2Config c = TinyConfig();
  Agent a(c, {kObs, kAct, 100}, 12);
  std::vector<float> obs = {0.5f, -0.5f, 0.1f, 0.0f}, action(kAct);
  for (int i = 0; i < 2; ++i) {
    a.Update(buffer);
    a.Act(obs, i == 0, false, action);
  }
  a.SaveCheckpoint(path, {{{"step", 42}}, {{"note", "hello"}}});
  const UpdateStats next = a.Update(buffer);
  std::vector<float> next_action(kAct);
  a.Act(obs, false, false, next_action);

  Agent b(c, {kObs, kAct, 100}, 99);  // another seed: everything must come from the file
  const CheckpointExtras extras = b.LoadCheckpoint(path);
  EXPECT_EQ(extras.counters.at("step"), 42);
  EXPECT_EQ(extras.text.at("note"), "hello");
  EXPECT_EQ(b.num_updates(), 2);
  const UpdateStats again = b.Update(buffer);
  std::vector<float> again_action(kAct);
  b.Act(obs, false, false, again_action);
  EXPECT_EQ(next.total_loss, again.total_loss);
  EXPECT_EQ(next.pi_loss, again.pi_loss);
  EXPECT_EQ(next.pi_scale, again.pi_scale);
  EXPECT_EQ(next_action, again_action);
  EXPECT_EQ(a.ExportPolicy().data, b.ExportPolicy().data);
  std::filesystem::remove(path);
}

TEST(AgentTest, CorruptTruncatedOrForeignCheckpointsAreClearErrorsAndChangeNothing) {
  const auto good = TempPath("flam_agent_good");
  const auto bad = TempPath("flam_agent_bad");
  TdMpc2Config c = TinyConfig();
  Agent source(c, {kObs, kAct, 100}, 1);
  source.Update(RandomBatch(3));
  source.SaveCheckpoint(good);
  std::string bytes;
  {
    std::ifstream in(good, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  auto write = [&](const std::string& content) {
    std::ofstream out(bad, std::ios::binary | std::ios::trunc);
    out << content;
  };
  Agent target(c, {kObs, kAct, 100}, 2);
  const ExportedPolicy before = target.ExportPolicy();
  auto expect_error = [&](const std::string& why) {
    EXPECT_THAT([&] { target.LoadCheckpoint(bad); },
                ::testing::ThrowsMessage<std::runtime_error>(HasSubstr(why)));
    EXPECT_EQ(target.ExportPolicy().data, before.data);
    EXPECT_EQ(target.num_updates(), 0);
  };
  write("definitely not a checkpoint");
  expect_error("not a readable checkpoint");
  write(bytes.substr(0, bytes.size() / 2));
  expect_error("not a readable checkpoint");
  {
    torch::serialize::OutputArchive foreign;
    foreign.write("weights", torch::ones({3}));
    foreign.save_to(bad.string());
  }
  expect_error("not a FLAM TD-MPC2 checkpoint");
  TdMpc2Config wider = c;
  wider.mlp_dim = 64;
  Agent(wider, {kObs, kAct, 100}, 1).SaveCheckpoint(bad);
  expect_error("differ");
  std::filesystem::remove(bad);
  expect_error("no such file");
  EXPECT_THAT([&] { source.SaveCheckpoint("/nonexistent_dir_flam/x.pt"); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("cannot be written")));
  target.LoadCheckpoint(good);
  EXPECT_EQ(target.ExportPolicy().data, source.ExportPolicy().data);
  std::filesystem::remove(good);
}

// What flam-render acts with: the acting weights of a checkpoint, the same export the learner
// would publish, read from the file or from its checkpoint directory.
TEST(AgentTest, APolicyReadFromACheckpointIsTheAgentsExport) {
  const auto dir =
      std::filesystem::temp_directory_path() /
      ("flam_policy_ckpt_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  std::filesystem::create_directories(dir);
  Agent a(TinyConfig(), {kObs, kAct, 100}, 5);
  a.SaveCheckpoint(dir / "agent.pt");
  const ExportedPolicy expected = a.ExportPolicy();
  for (const auto& path : {dir / "agent.pt", dir}) {
    const ExportedPolicy got = PolicyFromCheckpoint(path);
    EXPECT_EQ(got.model_spec, expected.model_spec);
    EXPECT_EQ(got.tensor_numel, expected.tensor_numel);
    EXPECT_EQ(got.data, expected.data);
  }
  // It acts: the export makes an ActingPolicy of the checkpoint's dims.
  ActingPolicy policy(PolicyFromCheckpoint(dir), 1);
  EXPECT_EQ(policy.obs_dim(), kObs);
  EXPECT_EQ(policy.action_dim(), kAct);
  { std::ofstream(dir / "agent.pt", std::ios::trunc) << "not a checkpoint"; }
  try {
    PolicyFromCheckpoint(dir);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr((dir / "agent.pt").string()));
  }
  std::filesystem::remove_all(dir);
}

TEST(RuntimeTest, DefaultThreadsAreAllUsableCoresAndBlasDoesNotOversubscribe) {
  const RuntimeInfo info = ConfigureRuntime(0, 0);
  EXPECT_EQ(info.torch_threads, info.cores);
  EXPECT_LE(info.torch_threads * (info.blas == "openblas-pthreads" ? info.blas_threads : 1),
            info.cores);
  const RuntimeInfo one = ConfigureRuntime(1, 0);
  EXPECT_EQ(one.torch_threads, 1);
  EXPECT_EQ(torch::get_num_threads(), 1);
  EXPECT_THAT([&] { ConfigureRuntime(info.cores + 1, 0); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("core")));
  if (!CudaAvailable()) {
    EXPECT_THAT([&] { CheckDevice("cuda"); },
                ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("without CUDA")));
  }
}

}  // namespace
}  // namespace flam::learner
