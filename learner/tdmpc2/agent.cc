#include "learner/tdmpc2/agent.h"

#include <ATen/CPUGeneratorImpl.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "common/atomic_file.h"
#include "common/seed.h"
#include "learner/tdmpc2/planner.h"
#include "learner/tdmpc2/runtime.h"
#include "learner/tdmpc2/world_model.h"

namespace flam::learner {
namespace {

constexpr const char* kCheckpointFormat = "flam-tdmpc2-checkpoint";
constexpr int64_t kCheckpointVersion = 1;
// Streams derived from the agent seed (common::DeriveSeed paths).
constexpr uint64_t kStreamTorch = 1;
constexpr uint64_t kStreamSample = 2;
constexpr uint64_t kStreamDropout = 3;
constexpr uint64_t kStreamInit = 4;
// Dropout sites: the value loss and the policy loss evaluate the online Qs in train mode.
constexpr uint64_t kSiteValue = 0;
constexpr uint64_t kSitePolicy = 1;

bool AllFinite(const std::vector<float>& v) {
  for (float x : v) {
    if (!std::isfinite(x)) return false;
  }
  return true;
}

torch::Tensor Blob(const std::vector<float>& v, const std::vector<int64_t>& shape,
                   torch::Device device) {
  const torch::Tensor host = torch::from_blob(const_cast<float*>(v.data()), shape, torch::kFloat32);
  return device.is_cpu() ? host : host.to(device);
}

// rho^t for t = 0..n-1 as a tensor.
torch::Tensor RhoWeights(double rho, int n, const torch::TensorOptions& opt) {
  std::vector<float> w(n);
  double r = 1.0;
  for (int t = 0; t < n; ++t, r *= rho) w[t] = static_cast<float>(r);
  return torch::tensor(w, opt);
}

std::string RngText(const std::mt19937_64& rng) {
  std::ostringstream os;
  os << rng;
  return os.str();
}

torch::Device DeviceFor(const std::string& name) {
  CheckDevice(name);
  return name == "cuda" ? torch::Device(torch::kCUDA, 0) : torch::Device(torch::kCPU);
}

[[noreturn]] void CheckpointError(const std::filesystem::path& path, const std::string& why) {
  throw std::runtime_error("checkpoint '" + path.string() + "': " + why);
}

// One checkpoint file, opened and checked (format, version, spec); every entry read through it is
// checked for its type, and every failure names the file and the entry.
class CheckpointReader {
 public:
  explicit CheckpointReader(const std::filesystem::path& path) : path_(path) {
    if (!std::filesystem::is_regular_file(path)) CheckpointError(path, "no such file");
    try {
      ar_.load_from(path.string());
    } catch (const std::exception&) {
      CheckpointError(path,
                      "not a readable checkpoint (corrupt, truncated or not a torch archive)");
    }
    c10::IValue format;
    if (!ar_.try_read("format", format) || !format.isString() ||
        format.toStringRef() != kCheckpointFormat) {
      CheckpointError(path, "not a FLAM TD-MPC2 checkpoint");
    }
    if (Int("version") != kCheckpointVersion) {
      CheckpointError(path, "checkpoint version " + std::to_string(Int("version")) +
                                " is not supported (expected " +
                                std::to_string(kCheckpointVersion) + ")");
    }
    try {
      spec_ = ParseModelSpec(String("spec"));
    } catch (const std::invalid_argument& e) {
      CheckpointError(path, e.what());
    }
  }

  c10::IValue Value(const std::string& key) {
    c10::IValue v;
    if (!ar_.try_read(key, v)) CheckpointError(path_, "entry '" + key + "' is missing");
    return v;
  }
  std::string String(const std::string& key) {
    const c10::IValue v = Value(key);
    if (!v.isString()) CheckpointError(path_, "entry '" + key + "' is not text");
    return v.toStringRef();
  }
  int64_t Int(const std::string& key) {
    const c10::IValue v = Value(key);
    if (!v.isInt()) CheckpointError(path_, "entry '" + key + "' is not an integer");
    return v.toInt();
  }
  torch::Tensor Tensor(const std::string& key, c10::IntArrayRef shape) {
    torch::Tensor t;
    if (!ar_.try_read(key, t)) CheckpointError(path_, "tensor '" + key + "' is missing");
    if (t.sizes() != shape || t.scalar_type() != torch::kFloat32) {
      CheckpointError(path_, "tensor '" + key + "' has the wrong shape or type");
    }
    return t;
  }
  const ModelSpec& spec() const { return spec_; }
  torch::serialize::InputArchive& archive() { return ar_; }

 private:
  std::filesystem::path path_;
  torch::serialize::InputArchive ar_;
  ModelSpec spec_;
};

}  // namespace

struct Agent::Impl {
  Impl(const TdMpc2Config& c, const EnvDims& env, uint64_t s)
      : cfg(c),
        dims(ResolveModelDims(c, env.obs_dim, env.action_dim)),
        planner_settings(ResolvePlannerSettings(c, env.action_dim, env.episode_length)),
        entropy_version(ParseEntropyVersion(c.entropy_version)),
        device(DeviceFor(c.device)),
        dropout_seed(common::DeriveSeed(s, {kStreamDropout})),
        rng(RandomSource::Create(device, common::DeriveSeed(s, {kStreamTorch}))),
        sample_rng(common::DeriveSeed(s, {kStreamSample})),
        dropout_gen(at::make_generator<at::CPUGeneratorImpl>(0)),
        model(dims, device),
        scale(c.tau, torch::TensorOptions().dtype(torch::kFloat32).device(device)),
        planner(planner_settings, dims, device) {
    at::Generator init_gen =
        at::make_generator<at::CPUGeneratorImpl>(common::DeriveSeed(s, {kStreamInit}));
    if (device.is_cpu()) {
      model.Initialize(init_gen);
    } else {
      // Initialise on the CPU generator, then copy, so the weights do not depend on the device.
      WorldModel host(dims, torch::kCPU);
      host.Initialize(init_gen);
      torch::NoGradGuard no_grad;
      const auto src = host.Parameters();
      const auto dst = model.Parameters();
      for (size_t i = 0; i < src.size(); ++i) dst[i].copy_(src[i]);
    }
    for (const auto& q : model.qs()) target_qs.push_back(q.CloneDetached());
    optim = MakeOptim();
    pi_optim = MakePiOptim();
  }

  std::unique_ptr<torch::optim::Adam> MakeOptim() const {
    // tdmpc2.py: Adam([{encoder, lr * enc_lr_scale}, {dynamics}, {reward}, {termination}, {Qs}],
    // lr); betas (0.9, 0.999), eps 1e-8.
    std::vector<torch::optim::OptimizerParamGroup> groups;
    groups.emplace_back(model.EncoderParameters(),
                        std::make_unique<torch::optim::AdamOptions>(cfg.lr * cfg.enc_lr_scale));
    groups.emplace_back(model.DynamicsRewardQParameters(),
                        std::make_unique<torch::optim::AdamOptions>(cfg.lr));
    return std::make_unique<torch::optim::Adam>(std::move(groups),
                                                torch::optim::AdamOptions(cfg.lr));
  }
  std::unique_ptr<torch::optim::Adam> MakePiOptim() const {
    return std::make_unique<torch::optim::Adam>(model.PiParameters(),
                                                torch::optim::AdamOptions(cfg.lr).eps(1e-5));
  }

  std::vector<torch::Tensor> TargetParameters() const {
    std::vector<torch::Tensor> p;
    for (const auto& q : target_qs) q.AppendParameters(p);
    return p;
  }
  std::vector<std::string> TargetNames() const {
    std::vector<std::string> n;
    for (size_t k = 0; k < target_qs.size(); ++k) {
      target_qs[k].AppendNames(QHeadName("target_q", k), n);
    }
    return n;
  }
  std::vector<torch::Tensor> OnlineQParameters() const {
    std::vector<torch::Tensor> p;
    for (const auto& q : model.qs()) q.AppendParameters(p);
    return p;
  }
  std::vector<torch::Tensor> WorldModelParameters() const {
    std::vector<torch::Tensor> p = model.EncoderParameters();
    for (auto& t : model.DynamicsRewardQParameters()) p.push_back(t);
    return p;
  }

  // Head k's dropout mask at `site` of the current update, independent of the other heads.
  DropoutMaskFn DropoutMasks(uint64_t site, std::vector<int64_t> shape) {
    if (dims.dropout <= 0) return {};
    const double keep = 1.0 - dims.dropout;
    return [this, site, keep, shape = std::move(shape)](int head) {
      const auto opt = torch::TensorOptions().dtype(torch::kFloat32).device(device);
      torch::Tensor mask = torch::empty(shape, opt);
      if (device.is_cpu()) {
        dropout_gen.set_current_seed(common::DeriveSeed(
            dropout_seed,
            {static_cast<uint64_t>(dropout_epoch), site, static_cast<uint64_t>(head)}));
        mask.bernoulli_(keep, dropout_gen);
      } else {
        mask.bernoulli_(keep, rng.device);
      }
      return mask.div_(keep);
    };
  }

  UpdateStats Update(const Batch& b) {
    const int h = cfg.horizon;
    if (b.horizon != h || b.obs_dim != dims.obs_dim || b.action_dim != dims.action_dim ||
        b.batch_size < 1 ||
        b.obs.size() != static_cast<size_t>(h + 1) * b.batch_size * dims.obs_dim ||
        b.action.size() != static_cast<size_t>(h) * b.batch_size * dims.action_dim ||
        b.reward.size() != static_cast<size_t>(h) * b.batch_size ||
        b.terminated.size() != static_cast<size_t>(h) * b.batch_size) {
      throw std::invalid_argument(
          "update batch: horizon " + std::to_string(b.horizon) + ", obs_dim " +
          std::to_string(b.obs_dim) + ", action_dim " + std::to_string(b.action_dim) +
          " (or its sizes) do not match the agent (horizon " + std::to_string(h) + ", obs_dim " +
          std::to_string(dims.obs_dim) + ", action_dim " + std::to_string(dims.action_dim) + ")");
    }
    UpdateStats stats;
    if (!AllFinite(b.obs) || !AllFinite(b.action) || !AllFinite(b.reward) ||
        !AllFinite(b.terminated)) {
      ++skipped;
      stats.status = UpdateStatus::kSkippedNonFinite;
      return stats;
    }
    const int64_t bs = b.batch_size;
    const int64_t a_dim = dims.action_dim;
    const auto opt = torch::TensorOptions().dtype(torch::kFloat32).device(device);
    const torch::Tensor obs = Blob(b.obs, {h + 1, bs, dims.obs_dim}, device);
    const torch::Tensor action = Blob(b.action, {h, bs, a_dim}, device);
    const torch::Tensor reward = Blob(b.reward, {h, bs, 1}, device);
    const torch::Tensor terminated = Blob(b.terminated, {h, bs, 1}, device);
    ++dropout_epoch;
    const bool sampled_only = cfg.eval_sampled_q_only;

    // 1. TD targets from the online encoder and two random target heads (no grad).
    torch::Tensor z0, next_z;
    if (cfg.encode_once) {
      const torch::Tensor z_all = model.Encode(obs);
      z0 = z_all[0];
      next_z = z_all.narrow(0, 1, h).detach();
    } else {
      torch::NoGradGuard no_grad;
      next_z = model.Encode(obs.narrow(0, 1, h));
    }
    torch::Tensor td;
    {
      torch::NoGradGuard no_grad;
      const torch::Tensor eps = torch::randn({h, bs, a_dim}, rng.device, opt);
      const torch::Tensor next_a = PolicyAction(model.PiHead(next_z), eps, dims);
      const std::array<int64_t, 2> pick = PickTwoHeads(dims.num_q, rng.cpu);
      const torch::Tensor q = TwoHeadValue(target_qs, torch::cat({next_z, next_a}, -1), pick,
                                           QReduce::kMin, sampled_only, model.codec(), {}, false);
      // Non-episodic (the reference default and the humanoid-bench fork): always bootstrap.
      td = dims.episodic ? reward + planner_settings.discount * (1 - terminated) * q
                         : reward + planner_settings.discount * q;
    }
    if (!cfg.encode_once) z0 = model.Encode(obs[0]);

    // 2. Latent rollout with rho-weighted consistency.
    std::vector<torch::Tensor> zs{z0};
    torch::Tensor z = z0;
    torch::Tensor consistency;
    double rho_t = 1.0;
    for (int t = 0; t < h; ++t, rho_t *= cfg.rho) {
      z = model.Next(z, action[t]);
      const torch::Tensor c = torch::mse_loss(z, next_z[t]) * rho_t;
      consistency = t == 0 ? c : consistency + c;
      zs.push_back(z);
    }
    const torch::Tensor zs_all = torch::stack(zs);  // (H+1) x B x L

    // 3-4. Reward, value (every head, own dropout mask) and termination losses.
    const torch::Tensor rho_h = RhoWeights(cfg.rho, h, opt);
    const torch::Tensor za = torch::cat({zs_all.narrow(0, 0, h), action}, -1);
    const torch::Tensor reward_ce =
        model.codec().SoftCrossEntropy(model.reward().Forward(za), reward);  // H x B x 1
    const torch::Tensor reward_loss = (reward_ce.mean({1, 2}) * rho_h).sum() / h;
    const DropoutMaskFn value_masks = DropoutMasks(kSiteValue, {h, bs, dims.mlp_dim});
    torch::Tensor value_loss;
    for (int k = 0; k < dims.num_q; ++k) {
      torch::Tensor mask;
      if (value_masks) mask = value_masks(k);
      const torch::Tensor logits = model.qs()[k].Forward(za, value_masks ? &mask : nullptr);
      const torch::Tensor ce = model.codec().SoftCrossEntropy(logits, td);
      const torch::Tensor v = (ce.mean({1, 2}) * rho_h).sum();
      value_loss = k == 0 ? v : value_loss + v;
    }
    value_loss = value_loss / (h * dims.num_q);
    consistency = consistency / h;
    torch::Tensor total = cfg.consistency_coef * consistency + cfg.reward_coef * reward_loss +
                          cfg.value_coef * value_loss;
    torch::Tensor termination_loss;
    if (dims.episodic) {
      termination_loss = torch::binary_cross_entropy_with_logits(
          model.TerminationLogit(zs_all.narrow(0, 1, h)), terminated);
      total = total + cfg.termination_coef * termination_loss;
    }

    // 5. World-model step: backward, clip at grad_clip_norm, Adam.
    total.backward();
    const double grad_norm =
        torch::nn::utils::clip_grad_norm_(WorldModelParameters(), cfg.grad_clip_norm);
    if (!std::isfinite(grad_norm)) {
      optim->zero_grad();
      ++skipped;
      stats.status = UpdateStatus::kSkippedNonFinite;
      return stats;
    }
    optim->step();
    optim->zero_grad();

    // 6. Policy step on the detached latents; Qs with their dropout, without their gradients.
    const torch::Tensor zs_d = zs_all.detach();
    const torch::Tensor eps = torch::randn({h + 1, bs, a_dim}, rng.device, opt);
    const PolicySample pol = PolicyFromHead(model.PiHead(zs_d), eps, dims, entropy_version);
    const std::array<int64_t, 2> pick = PickTwoHeads(dims.num_q, rng.cpu);
    const torch::Tensor q = TwoHeadValue(
        model.qs(), torch::cat({zs_d, pol.action}, -1), pick, QReduce::kAvg, sampled_only,
        model.codec(), DropoutMasks(kSitePolicy, {h + 1, bs, dims.mlp_dim}), /*detach=*/true);
    scale.Update(q[0]);
    const torch::Tensor rho_h1 = RhoWeights(cfg.rho, h + 1, opt);
    const torch::Tensor pi_loss =
        ((-(cfg.entropy_coef * pol.entropy_bonus + q / scale.value())).mean({1, 2}) * rho_h1)
            .mean();
    pi_loss.backward();
    const double pi_grad_norm =
        torch::nn::utils::clip_grad_norm_(model.PiParameters(), cfg.grad_clip_norm);
    if (std::isfinite(pi_grad_norm)) pi_optim->step();
    pi_optim->zero_grad();

    // 7. Polyak update of the target Qs.
    {
      torch::NoGradGuard no_grad;
      const auto online = OnlineQParameters();
      const auto target = TargetParameters();
      for (size_t i = 0; i < online.size(); ++i) target[i].lerp_(online[i], cfg.tau);
    }
    ++updates;

    stats.consistency_loss = consistency.item<double>();
    stats.reward_loss = reward_loss.item<double>();
    stats.value_loss = value_loss.item<double>();
    stats.termination_loss = termination_loss.defined() ? termination_loss.item<double>() : 0.0;
    stats.total_loss = total.item<double>();
    stats.grad_norm = grad_norm;
    stats.pi_loss = pi_loss.item<double>();
    stats.pi_grad_norm = pi_grad_norm;
    stats.pi_entropy = pol.entropy.mean().item<double>();
    stats.pi_scale = scale.value().item<double>();
    return stats;
  }

  void Save(const std::filesystem::path& path, const CheckpointExtras& extras) const {
    torch::serialize::OutputArchive ar;
    ar.write("format", c10::IValue(std::string(kCheckpointFormat)));
    ar.write("version", c10::IValue(kCheckpointVersion));
    ModelSpec spec;
    spec.dims = dims;
    spec.planner = planner_settings;
    ar.write("spec", c10::IValue(ModelSpecToJson(spec)));
    const auto params = model.Parameters();
    const auto names = model.ParameterNames();
    for (size_t i = 0; i < params.size(); ++i) ar.write("model." + names[i], params[i].detach());
    const auto tparams = TargetParameters();
    const auto tnames = TargetNames();
    for (size_t i = 0; i < tparams.size(); ++i) ar.write(tnames[i], tparams[i]);
    torch::serialize::OutputArchive optim_ar, pi_optim_ar;
    optim->save(optim_ar);
    pi_optim->save(pi_optim_ar);
    ar.write("optim", optim_ar);
    ar.write("pi_optim", pi_optim_ar);
    ar.write("scale", scale.value());
    ar.write("prev_mean", planner.prev_mean());
    ar.write("updates", c10::IValue(updates));
    ar.write("skipped", c10::IValue(skipped));
    ar.write("dropout_epoch", c10::IValue(dropout_epoch));
    ar.write("dropout_seed", c10::IValue(static_cast<int64_t>(dropout_seed)));
    ar.write("rng.cpu", rng.cpu.get_state());
    if (!device.is_cpu()) ar.write("rng.device", rng.device.get_state());
    ar.write("rng.sample", c10::IValue(RngText(sample_rng)));
    nlohmann::json ex;
    ex["counters"] = extras.counters;
    ex["text"] = extras.text;
    ar.write("extras", c10::IValue(ex.dump()));
    // Serialized in memory, then written by common::WriteFileAtomically: libtorch's own file
    // writer throws from its destructor when the disk is full, which ends the process.
    std::ostringstream bytes;
    try {
      ar.save_to(bytes);
    } catch (const c10::Error& e) {
      CheckpointError(path, std::string("cannot be serialized: ") + e.what_without_backtrace());
    }
    try {
      common::WriteFileAtomically(path, bytes.view());
    } catch (const std::exception& e) {
      CheckpointError(path, std::string("cannot be written: ") + e.what());
    }
  }

  CheckpointExtras Load(const std::filesystem::path& path) {
    CheckpointReader reader(path);
    torch::serialize::InputArchive& ar = reader.archive();
    const ModelSpec& spec = reader.spec();
    if (!(spec.dims == dims)) {
      CheckpointError(path, "it was written for obs_dim " + std::to_string(spec.dims.obs_dim) +
                                ", action_dim " + std::to_string(spec.dims.action_dim) +
                                ", latent_dim " + std::to_string(spec.dims.latent_dim) +
                                ", mlp_dim " + std::to_string(spec.dims.mlp_dim) +
                                " (or other dims) that differ from this agent's");
    }
    // Read everything before changing anything.
    const auto params = model.Parameters();
    const auto names = model.ParameterNames();
    std::vector<torch::Tensor> new_params, new_targets;
    for (size_t i = 0; i < params.size(); ++i) {
      new_params.push_back(reader.Tensor("model." + names[i], params[i].sizes()));
    }
    const auto tparams = TargetParameters();
    const auto tnames = TargetNames();
    for (size_t i = 0; i < tparams.size(); ++i) {
      new_targets.push_back(reader.Tensor(tnames[i], tparams[i].sizes()));
    }
    const torch::Tensor new_scale = reader.Tensor("scale", scale.value().sizes());
    const torch::Tensor new_prev_mean = reader.Tensor("prev_mean", planner.prev_mean().sizes());
    const int64_t new_updates = reader.Int("updates");
    const int64_t new_skipped = reader.Int("skipped");
    const int64_t new_dropout_epoch = reader.Int("dropout_epoch");
    const auto new_dropout_seed = static_cast<uint64_t>(reader.Int("dropout_seed"));
    torch::Tensor cpu_state, device_state;
    if (!ar.try_read("rng.cpu", cpu_state)) CheckpointError(path, "entry 'rng.cpu' is missing");
    if (!device.is_cpu() && !ar.try_read("rng.device", device_state)) {
      CheckpointError(path, "entry 'rng.device' is missing");
    }
    std::mt19937_64 new_sample_rng;
    {
      std::istringstream is(reader.String("rng.sample"));
      is >> new_sample_rng;
      if (!is) CheckpointError(path, "entry 'rng.sample' is not an mt19937_64 state");
    }
    CheckpointExtras extras;
    try {
      const nlohmann::json ex = nlohmann::json::parse(reader.String("extras"));
      extras.counters = ex.at("counters").get<std::map<std::string, int64_t>>();
      extras.text = ex.at("text").get<std::map<std::string, std::string>>();
    } catch (const nlohmann::json::exception& e) {
      CheckpointError(path, std::string("entry 'extras' is malformed: ") + e.what());
    }
    auto new_optim = MakeOptim();
    auto new_pi_optim = MakePiOptim();
    try {
      torch::serialize::InputArchive optim_ar, pi_optim_ar;
      if (!ar.try_read("optim", optim_ar) || !ar.try_read("pi_optim", pi_optim_ar)) {
        CheckpointError(path, "optimizer state is missing");
      }
      new_optim->load(optim_ar);
      new_pi_optim->load(pi_optim_ar);
    } catch (const c10::Error&) {
      CheckpointError(path, "optimizer state does not fit this agent");
    }
    at::Generator cpu_check = rng.cpu.clone();
    try {
      cpu_check.set_state(cpu_state);
      if (device_state.defined()) rng.device.clone().set_state(device_state);
    } catch (const c10::Error&) {
      CheckpointError(path, "RNG state is malformed");
    }

    // Commit.
    torch::NoGradGuard no_grad;
    for (size_t i = 0; i < params.size(); ++i) params[i].copy_(new_params[i]);
    for (size_t i = 0; i < tparams.size(); ++i) tparams[i].copy_(new_targets[i]);
    scale.mutable_value().copy_(new_scale);
    planner.set_prev_mean(new_prev_mean);
    optim = std::move(new_optim);
    pi_optim = std::move(new_pi_optim);
    updates = new_updates;
    skipped = new_skipped;
    dropout_epoch = new_dropout_epoch;
    dropout_seed = new_dropout_seed;
    rng.cpu.set_state(cpu_state);
    if (device_state.defined()) rng.device.set_state(device_state);
    sample_rng = new_sample_rng;
    return extras;
  }

  TdMpc2Config cfg;
  ModelDims dims;
  PlannerSettings planner_settings;
  EntropyVersion entropy_version;
  torch::Device device;
  uint64_t dropout_seed;  // masks: DeriveSeed(dropout_seed, {update, site, head})
  RandomSource rng;
  std::mt19937_64 sample_rng;
  at::Generator dropout_gen;
  WorldModel model;
  std::vector<Mlp> target_qs;
  std::unique_ptr<torch::optim::Adam> optim;
  std::unique_ptr<torch::optim::Adam> pi_optim;
  RunningScale scale;
  Planner planner;
  Batch batch;
  int64_t updates = 0;
  int64_t skipped = 0;
  int64_t dropout_epoch = 0;
};

Agent::Agent(const TdMpc2Config& cfg, const EnvDims& env, uint64_t seed)
    : impl_(std::make_unique<Impl>(cfg, env, seed)) {}
Agent::~Agent() = default;

const TdMpc2Config& Agent::config() const { return impl_->cfg; }
const ModelDims& Agent::dims() const { return impl_->dims; }
const PlannerSettings& Agent::planner() const { return impl_->planner_settings; }
int64_t Agent::num_parameters() const { return impl_->model.NumParameters(); }
int64_t Agent::num_updates() const { return impl_->updates; }
int64_t Agent::skipped_updates() const { return impl_->skipped; }

void Agent::Act(std::span<const float> obs, bool t0, bool eval_mode, std::span<float> action) {
  Impl& m = *impl_;
  CopyAction(m.planner.Act(m.model, ObsTensor(obs, m.dims.obs_dim, m.device), t0, eval_mode, m.rng),
             action);
}

UpdateStats Agent::Update(const ReplayBuffer& buffer) {
  Impl& m = *impl_;
  if (!buffer.Sample(m.cfg.batch_size, m.sample_rng, m.batch)) {
    UpdateStats s;
    s.status = UpdateStatus::kNoData;
    return s;
  }
  return m.Update(m.batch);
}

UpdateStats Agent::Update(const Batch& batch) { return impl_->Update(batch); }

void Agent::SaveCheckpoint(const std::filesystem::path& path,
                           const CheckpointExtras& extras) const {
  impl_->Save(path, extras);
}

CheckpointExtras Agent::LoadCheckpoint(const std::filesystem::path& path) {
  return impl_->Load(path);
}

ExportedPolicy Agent::ExportPolicy() const {
  return ExportWorldModel(impl_->model, impl_->planner_settings);
}

void Agent::LoadPolicyWeights(const ExportedPolicy& weights) {
  ImportWorldModel(weights, impl_->model);
  torch::NoGradGuard no_grad;
  const auto online = impl_->OnlineQParameters();
  const auto target = impl_->TargetParameters();
  for (size_t i = 0; i < online.size(); ++i) target[i].copy_(online[i]);
}

ExportedPolicy PolicyFromCheckpoint(const std::filesystem::path& path) {
  std::filesystem::path file = path;
  if (std::filesystem::is_directory(file)) file /= "agent.pt";
  CheckpointReader reader(file);
  const ModelSpec& spec = reader.spec();
  WorldModel model(spec.dims, torch::Device(torch::kCPU));
  {
    torch::NoGradGuard no_grad;
    const auto params = model.Parameters();
    const auto names = model.ParameterNames();
    for (size_t i = 0; i < params.size(); ++i) {
      params[i].copy_(reader.Tensor("model." + names[i], params[i].sizes()));
    }
  }
  return ExportWorldModel(model, spec.planner);
}

}  // namespace flam::learner
