#include "learner/train/trainer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "common/csv.h"
#include "common/log.h"
#include "common/seed.h"
#include "common/shutdown.h"

namespace flam::learner {
namespace {

// Streams derived from the run seed.
constexpr uint64_t kStreamAgent = 10;
constexpr uint64_t kStreamActions = 11;
constexpr uint64_t kStreamTrainEpisode = 12;
constexpr uint64_t kStreamEvalEpisode = 13;

const std::vector<std::string> kTrainColumns = {
    "step",        "episode",          "return",       "length",      "terminated",
    "updates",     "consistency_loss", "reward_loss",  "value_loss",  "total_loss",
    "grad_norm",   "pi_loss",          "pi_grad_norm", "pi_entropy",  "pi_scale",
    "steps_per_s", "elapsed_s",        "stab_return",  "train_return"};
const std::vector<std::string> kEvalColumns = {"step",        "episode",  "mean_return",
                                               "mean_length", "episodes", "elapsed_s"};

using Clock = std::chrono::steady_clock;

std::string Duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const auto s = static_cast<int64_t>(seconds);
  std::ostringstream os;
  if (s >= 3600)
    os << s / 3600 << "h" << (s % 3600) / 60 << "m";
  else if (s >= 60)
    os << s / 60 << "m" << s % 60 << "s";
  else
    os << s << "s";
  return os.str();
}

std::string RngText(const std::mt19937_64& rng) {
  std::ostringstream os;
  os << rng;
  return os.str();
}

}  // namespace

struct Trainer::Logs {
  std::unique_ptr<common::CsvWriter> train;
  std::unique_ptr<common::CsvWriter> eval;
  Clock::time_point start = Clock::now();
  int64_t start_step = 0;
  Clock::time_point last_progress = Clock::now();
  int64_t last_progress_step = 0;
  double StepsPerSecond(int64_t step) const {
    const double s = std::chrono::duration<double>(Clock::now() - start).count();
    return s > 0 ? (step - start_step) / s : 0.0;
  }
  double elapsed_before = 0;  // seconds of earlier runs (resume)
  double Elapsed() const {
    return elapsed_before + std::chrono::duration<double>(Clock::now() - start).count();
  }
};

struct Trainer::Gauges {
  explicit Gauges(common::MetricsRegistry& m)
      : env_steps(m.GetGauge("flam_train_env_steps", "env steps taken")),
        updates(m.GetGauge("flam_train_updates", "TD-MPC2 updates applied")),
        skipped(m.GetGauge("flam_train_skipped_updates", "updates skipped (non-finite)")),
        episode_return(m.GetGauge("flam_train_episode_return", "return of the last episode")),
        eval_return(m.GetGauge("flam_train_eval_return", "mean return of the last evaluation")),
        steps_per_second(m.GetGauge("flam_train_steps_per_second", "env steps per second")) {}
  common::Gauge& env_steps;
  common::Gauge& updates;
  common::Gauge& skipped;
  common::Gauge& episode_return;
  common::Gauge& eval_return;
  common::Gauge& steps_per_second;
};

void Trainer::set_metrics(common::MetricsRegistry* metrics) {
  gauges_ = metrics ? std::make_unique<Gauges>(*metrics) : nullptr;
}

void Trainer::set_labeler(EpisodeLabeler* labeler) {
  if (labeler && env_.pose_dim() <= 0) {
    throw std::invalid_argument("env '" + env_.name() +
                                "' has no robot pose, so it cannot get the stabilizing reward "
                                "(set lambda to 0)");
  }
  labeler_ = labeler;
}

void Trainer::AppendPose() {
  if (!labeler_) return;
  const size_t rows = ep_pose_.size();
  ep_pose_.resize(rows + static_cast<size_t>(env_.pose_dim()));
  env_.WritePose(std::span<float>(ep_pose_).subspan(rows));
}

Trainer::Trainer(const TrainLocalConfig& cfg, Env& env)
    : cfg_(cfg), env_(env), action_rng_(common::DeriveSeed(cfg.run.seed, {kStreamActions})) {
  work_dir_ = cfg.work_dir.empty() ? std::filesystem::path("runs") / cfg.run.task /
                                         ("seed" + std::to_string(cfg.run.seed))
                                   : std::filesystem::path(cfg.work_dir);
  std::filesystem::create_directories(work_dir_);
  const int t_max = env.max_episode_steps();
  if (t_max < 1) throw std::invalid_argument("env '" + env.name() + "' has no episode length");
  // online_trainer / envs: seed_steps = max(1000, 5 * episode_length).
  seed_steps_ = cfg.seed_steps > 0 ? cfg.seed_steps : std::max<int64_t>(1000, 5 * int64_t{t_max});
  agent_ = std::make_unique<Agent>(cfg.agent, EnvDims{env.obs_dim(), env.action_dim(), t_max},
                                   common::DeriveSeed(cfg.run.seed, {kStreamAgent}));
  // The reference caps the capacity at min(buffer_size, steps); here memory is only touched as
  // episodes arrive, and a fixed capacity keeps a resumed run with more steps identical.
  buffer_ = std::make_unique<ReplayBuffer>(
      env.obs_dim(), env.action_dim(), std::max<int64_t>(cfg.buffer_size, cfg.agent.horizon + 1),
      cfg.agent.horizon);
  ep_obs_.reserve(static_cast<size_t>(t_max + 1) * env.obs_dim());
  ep_action_.reserve(static_cast<size_t>(t_max) * env.action_dim());
  ep_reward_.reserve(t_max);
  logs_ = std::make_unique<Logs>();
}

Trainer::~Trainer() = default;

void Trainer::Resume() {
  const auto ckpt = work_dir_ / "checkpoint.pt";
  const CheckpointExtras ex = agent_->LoadCheckpoint(ckpt);
  auto counter = [&](const std::string& key) {
    auto it = ex.counters.find(key);
    if (it == ex.counters.end()) {
      throw std::runtime_error("checkpoint '" + ckpt.string() + "': no trainer counter '" + key +
                               "' (written by another program?)");
    }
    return it->second;
  };
  step_ = counter("step");
  episode_ = counter("episode");
  eval_round_ = counter("eval_round");
  // Checkpoints written before updates could wait have no such counter: nothing was owed.
  const auto pending = ex.counters.find("pending_updates");
  pending_updates_ = pending == ex.counters.end() ? 0 : pending->second;
  if (counter("obs_dim") != env_.obs_dim() || counter("action_dim") != env_.action_dim()) {
    throw std::runtime_error("checkpoint '" + ckpt.string() + "' was written for another env");
  }
  auto it = ex.text.find("action_rng");
  if (it == ex.text.end()) throw std::runtime_error("checkpoint has no action_rng state");
  std::istringstream is(it->second);
  is >> action_rng_;
  if (!is) throw std::runtime_error("checkpoint: malformed action_rng state");
  const auto buffer_file = work_dir_ / "buffer.bin";
  if (std::filesystem::exists(buffer_file)) {
    buffer_->Load(buffer_file);
  } else {
    common::WarnOnce("trainer.resume.nobuffer",
                     "resuming without a replay buffer file (" + buffer_file.string() + ")");
  }
  logs_->elapsed_before = static_cast<double>(counter("elapsed_ms")) / 1000.0;
  resumed_ = true;
  spdlog::info("resumed from {} at step {} (episode {}, {} updates, {} buffered transitions)",
               ckpt.string(), step_, episode_, agent_->num_updates(), buffer_->Stats().transitions);
}

void Trainer::Checkpoint() {
  CheckpointExtras ex;
  ex.counters = {{"step", step_},
                 {"episode", episode_},
                 {"eval_round", eval_round_},
                 {"pending_updates", pending_updates_},
                 {"obs_dim", env_.obs_dim()},
                 {"action_dim", env_.action_dim()},
                 {"elapsed_ms", static_cast<int64_t>(logs_->Elapsed() * 1000)}};
  ex.text = {{"action_rng", RngText(action_rng_)}, {"task", cfg_.run.task}};
  if (cfg_.save_buffer) buffer_->Save(work_dir_ / "buffer.bin");
  agent_->SaveCheckpoint(work_dir_ / "checkpoint.pt", ex);
  spdlog::info("checkpoint at step {} in {}", step_, work_dir_.string());
}

EvalRecord Trainer::Evaluate() {
  EvalRecord rec;
  rec.step = step_;
  std::vector<float> obs(env_.obs_dim());
  std::vector<float> action(env_.action_dim());
  for (int i = 0; i < cfg_.eval_episodes; ++i) {
    env_.Reset(
        common::DeriveSeed(cfg_.run.seed, {kStreamEvalEpisode, static_cast<uint64_t>(eval_round_),
                                           static_cast<uint64_t>(i)}),
        obs);
    const bool watched =
        i == 0 && eval_observer_ != nullptr && eval_observer_->BeginEpisode(eval_round_, step_);
    double ret = 0;
    int t = 0;
    for (bool done = false; !done;) {
      agent_->Act(obs, t == 0, /*eval_mode=*/true, action);
      const StepResult r = env_.Step(action, obs);
      ret += r.reward;
      ++t;
      if (watched) eval_observer_->Frame(t, r.reward, ret);
      done = r.terminated || r.truncated || t >= env_.max_episode_steps();
    }
    if (watched) eval_observer_->EndEpisode();
    rec.mean_return += ret / cfg_.eval_episodes;
    rec.mean_length += static_cast<double>(t) / cfg_.eval_episodes;
  }
  ++eval_round_;
  logs_->eval->Row({static_cast<double>(step_), static_cast<double>(episode_), rec.mean_return,
                    rec.mean_length, static_cast<double>(cfg_.eval_episodes), logs_->Elapsed()});
  spdlog::info("eval at step {}: return {:.2f}, length {:.0f} ({} episodes)", step_,
               rec.mean_return, rec.mean_length, cfg_.eval_episodes);
  return rec;
}

void Trainer::LogProgress(bool force) {
  const auto now = Clock::now();
  const double since = std::chrono::duration<double>(now - logs_->last_progress).count();
  if (!force && since < cfg_.progress_interval) return;
  const double rate = since > 0 ? (step_ - logs_->last_progress_step) / since : 0.0;
  const double eta = rate > 0 ? (cfg_.steps - step_) / rate : NAN;
  const std::string eval =
      result_.evals.empty() ? "-" : fmt::format("{:.1f}", result_.evals.back().mean_return);
  spdlog::info(
      "step {}/{} ({:.1f}%) | {:.2f} steps/s | episode {} return {:.1f} | eval {} | "
      "updates {} | ETA {}",
      step_, cfg_.steps, 100.0 * step_ / cfg_.steps, rate, episode_, last_return_, eval,
      agent_->num_updates(), Duration(eta));
  logs_->last_progress = now;
  logs_->last_progress_step = step_;
  if (gauges_) {
    gauges_->env_steps.Set(static_cast<double>(step_));
    gauges_->updates.Set(static_cast<double>(agent_->num_updates()));
    gauges_->skipped.Set(static_cast<double>(agent_->skipped_updates()));
    gauges_->episode_return.Set(last_return_);
    if (!result_.evals.empty()) gauges_->eval_return.Set(result_.evals.back().mean_return);
    gauges_->steps_per_second.Set(rate);
  }
}

void Trainer::EpisodeBoundary() {
  if (step_ % cfg_.eval_freq == 0) eval_next_ = true;
  if (eval_next_ && cfg_.eval_episodes > 0) {
    result_.evals.push_back(Evaluate());
    eval_next_ = false;
  }
  if (step_ > 0) {
    double stab_return = NAN;
    double train_return = ep_return_;
    const std::vector<float>* train_reward = &ep_reward_;
    if (labeler_) {
      ep_train_reward_.resize(ep_reward_.size());
      stab_return =
          labeler_->Label(static_cast<uint64_t>(episode_), ep_pose_, ep_reward_, ep_train_reward_);
      train_return = 0;
      for (const float r : ep_train_reward_) train_return += r;
      train_reward = &ep_train_reward_;
    }
    // The reference adds the finished episode here, at the start of the next loop iteration.
    buffer_->AddEpisode({0, 0, static_cast<uint64_t>(episode_)}, ep_obs_, ep_action_, *train_reward,
                        terminated_, !terminated_);
    last_return_ = ep_return_;
    const UpdateStats& s = last_stats_;
    logs_->train->Row({static_cast<double>(step_), static_cast<double>(episode_), ep_return_,
                       static_cast<double>(ep_reward_.size()), terminated_ ? 1.0 : 0.0,
                       static_cast<double>(agent_->num_updates()), s.consistency_loss,
                       s.reward_loss, s.value_loss, s.total_loss, s.grad_norm, s.pi_loss,
                       s.pi_grad_norm, s.pi_entropy, s.pi_scale, logs_->StepsPerSecond(step_),
                       logs_->Elapsed(), stab_return, train_return});
    ++episode_;
    ++result_.episodes;
  }
  if (step_ >= next_checkpoint_) {
    Checkpoint();
    next_checkpoint_ = (step_ / cfg_.checkpoint_freq + 1) * cfg_.checkpoint_freq;
  }
}

TrainResult Trainer::Run() {
  logs_->train =
      std::make_unique<common::CsvWriter>(work_dir_ / "train.csv", kTrainColumns, resumed_);
  logs_->eval = std::make_unique<common::CsvWriter>(work_dir_ / "eval.csv", kEvalColumns, resumed_);
  logs_->start = Clock::now();
  logs_->start_step = step_;
  logs_->last_progress = logs_->start;
  logs_->last_progress_step = step_;
  const int t_max = env_.max_episode_steps();
  std::vector<float> obs(env_.obs_dim());
  std::vector<float> action(env_.action_dim());
  std::uniform_real_distribution<float> uniform(-1.0f, 1.0f);
  next_checkpoint_ = cfg_.checkpoint_freq > 0
                         ? (step_ / cfg_.checkpoint_freq + 1) * cfg_.checkpoint_freq
                         : std::numeric_limits<int64_t>::max();
  // A checkpoint is taken inside the episode-boundary block, so a resumed run starts right after
  // it, with the next episode's Reset.
  bool done = true;
  bool skip_boundary = resumed_;
  int t = 0;
  result_.env_steps = step_;

  while (step_ <= cfg_.steps) {
    if (done) {
      if (!skip_boundary) EpisodeBoundary();
      skip_boundary = false;
      env_.Reset(
          common::DeriveSeed(cfg_.run.seed, {kStreamTrainEpisode, static_cast<uint64_t>(episode_)}),
          obs);
      ep_obs_.assign(obs.begin(), obs.end());
      ep_pose_.clear();
      AppendPose();
      ep_action_.clear();
      ep_reward_.clear();
      t = 0;
      ep_return_ = 0;
      done = false;
    } else if (step_ % cfg_.eval_freq == 0) {
      eval_next_ = true;
    }

    if (step_ > seed_steps_) {
      agent_->Act(obs, t == 0, /*eval_mode=*/false, action);
    } else {
      for (float& x : action) x = uniform(action_rng_);
    }
    const StepResult r = env_.Step(action, obs);
    ++t;
    ep_obs_.insert(ep_obs_.end(), obs.begin(), obs.end());
    ep_action_.insert(ep_action_.end(), action.begin(), action.end());
    ep_reward_.push_back(static_cast<float>(r.reward));
    AppendPose();
    ep_return_ += r.reward;
    terminated_ = r.terminated;
    done = r.terminated || r.truncated || t >= t_max;

    if (step_ >= seed_steps_) {
      // The seed burst (seed_steps updates at step seed_steps), then one update per step. Updates
      // that find no complete episode in the buffer yet are owed, not dropped: they run as soon as
      // one is there (a seed phase shorter than an episode).
      const int64_t n = step_ == seed_steps_ ? seed_steps_ : 1;
      if (n > 1) spdlog::info("pretraining on seed data: {} updates", n);
      pending_updates_ += n;
      while (pending_updates_ > 0 && !common::ShutdownRequested()) {
        const UpdateStats s = agent_->Update(*buffer_);
        if (s.status == UpdateStatus::kNoData) {
          common::WarnOnce("trainer.nodata",
                           "no complete episode with horizon+1 entries in the buffer yet; the "
                           "updates wait for the first one (counted as updates_waiting)");
          break;
        }
        if (s.status == UpdateStatus::kApplied) last_stats_ = s;
        --pending_updates_;
        if (n > 1) LogProgress(false);
      }
    }
    ++step_;
    result_.env_steps = step_;
    LogProgress(false);
    if (common::ShutdownRequested()) {
      result_.interrupted = true;
      break;
    }
  }
  LogProgress(true);
  // A run that ends on an episode end finishes the boundary (so that a resumed run continues
  // exactly as an uninterrupted one); otherwise the open episode is dropped.
  // A finished run that is resumed ran no step: it has no open episode to finish.
  if (done && !result_.interrupted && !ep_reward_.empty()) {
    next_checkpoint_ = std::numeric_limits<int64_t>::max();
    EpisodeBoundary();
  }
  Checkpoint();
  // The final evaluation. Evaluations run at the first episode end after each multiple of
  // eval_freq; where episodes end early (a humanoid that falls) the last of them can lie thousands
  // of steps before the end of the budget, so a run that did not just evaluate evaluates the
  // weights it ends with. After the checkpoint: a run resumed with a larger budget continues from
  // the state before this evaluation, exactly as a run that never stopped.
  if (!result_.interrupted && cfg_.eval_episodes > 0 && step_ > cfg_.steps &&
      (result_.evals.empty() || result_.evals.back().step < cfg_.steps)) {
    result_.evals.push_back(Evaluate());
  }
  result_.updates = agent_->num_updates();
  result_.updates_waiting = pending_updates_;
  if (pending_updates_ > 0) {
    spdlog::warn("{} updates were still waiting for a complete episode when the run ended",
                 pending_updates_);
  }
  return result_;
}

}  // namespace flam::learner
