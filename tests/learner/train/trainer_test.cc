#include "learner/train/trainer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>

#include "common/csv.h"
#include "common/log.h"
#include "common/shutdown.h"

namespace flam::learner {
namespace {

// A point mass on a line: obs (x, v), force a in [-1, 1], reward -x^2, 20 steps per episode.
class PointMass : public Env {
 public:
  std::string name() const override { return "point-mass"; }
  int obs_dim() const override { return 2; }
  int action_dim() const override { return 1; }
  int max_episode_steps() const override { return 20; }
  void Reset(uint64_t seed, std::span<float> obs) override {
    std::mt19937_64 rng(seed);
    x_ = std::uniform_real_distribution<double>(-1, 1)(rng);
    v_ = 0;
    t_ = 0;
    Write(obs);
  }
  int pose_dim() const override { return 1; }
  void WritePose(std::span<float> pose) const override { pose[0] = static_cast<float>(x_); }
  StepResult Step(std::span<const float> action, std::span<float> obs) override {
    v_ += 0.1 * action[0];
    x_ += 0.1 * v_;
    ++t_;
    Write(obs);
    return {-x_ * x_, false, t_ >= 20};
  }

 private:
  void Write(std::span<float> obs) const {
    obs[0] = static_cast<float>(x_);
    obs[1] = static_cast<float>(v_);
  }
  double x_ = 0, v_ = 0;
  int t_ = 0;
};

TrainLocalConfig TinyConfig(const std::filesystem::path& dir, int64_t steps) {
  TrainLocalConfig c;
  TdMpc2Config& a = c.agent;
  SetCustomModel(a, /*enc_dim=*/16, /*mlp_dim=*/16, /*latent_dim=*/16, /*num_q=*/2);
  a.batch_size = 8;
  a.num_samples = 16;
  a.num_elites = 4;
  a.num_pi_trajs = 2;
  a.iterations = 2;
  c.run.task = "point-mass";
  c.steps = steps;
  c.seed_steps = 40;
  c.eval_freq = 50;
  c.eval_episodes = 1;
  c.buffer_size = 10000;
  c.run.seed = 3;
  c.work_dir = dir.string();
  c.progress_interval = 1e6;
  return c;
}

std::filesystem::path TempDir(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() /
           (name + "_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  std::filesystem::remove_all(d);
  return d;
}

TEST(TrainerTest, RunsTheReferenceLoopOfSeedStepsBurstAndOneUpdatePerStep) {
  spdlog::set_level(spdlog::level::warn);
  const auto dir = TempDir("flam_trainer_loop");
  PointMass env;
  Trainer trainer(TinyConfig(dir, 100), env);
  const TrainResult r = trainer.Run();
  // Steps 0..100; a burst of seed_steps = 40 updates at step 40, then one per step 41..100.
  EXPECT_EQ(r.env_steps, 101);
  EXPECT_EQ(r.updates, 40 + 60);
  EXPECT_EQ(r.episodes, 5);
  // Evaluations at the episode ends after steps 0, 50 and 100: steps 0, 60 and 100.
  ASSERT_EQ(r.evals.size(), 3u);
  EXPECT_EQ(r.evals[0].step, 0);
  EXPECT_EQ(r.evals[1].step, 60);
  EXPECT_EQ(r.evals[2].step, 100);
  EXPECT_EQ(r.evals[0].mean_length, 20);
  const common::CsvTable train = common::ReadCsv(dir / "train.csv");
  ASSERT_EQ(train.rows.size(), 5u);
  EXPECT_EQ(train.rows.back()[train.Column("step")], 100);
  EXPECT_EQ(train.rows.back()[train.Column("updates")], 100 - 1);
  EXPECT_GT(train.rows.back()[train.Column("total_loss")], 0);
  EXPECT_EQ(common::ReadCsv(dir / "eval.csv").rows.size(), 3u);
  EXPECT_TRUE(std::filesystem::exists(dir / "checkpoint.pt"));
  EXPECT_TRUE(std::filesystem::exists(dir / "buffer.bin"));
  std::filesystem::remove_all(dir);
}

TEST(TrainerTest, ASeedPhaseShorterThanAnEpisodeOwesItsBurstInsteadOfDroppingIt) {
  // seed_steps 10 < the 20-step episode: at step 10 the buffer has no complete episode, so the
  // burst of 10 updates waits for the first episode end (step 19) and runs then, in full.
  spdlog::set_level(spdlog::level::warn);
  const auto dir = TempDir("flam_trainer_short_seed");
  PointMass env;
  TrainLocalConfig c = TinyConfig(dir, 60);
  c.seed_steps = 10;
  Trainer trainer(c, env);
  const TrainResult r = trainer.Run();
  EXPECT_EQ(r.env_steps, 61);
  EXPECT_EQ(r.updates, 10 + 50);  // burst + one per step 11..60, nothing dropped
  EXPECT_EQ(r.updates_waiting, 0);
  std::filesystem::remove_all(dir);
}

TEST(TrainerTest, AResumedRunContinuesExactlyLikeAnUninterruptedOne) {
  spdlog::set_level(spdlog::level::warn);
  const auto straight_dir = TempDir("flam_trainer_straight");
  const auto split_dir = TempDir("flam_trainer_split");
  PointMass env;
  // 140 steps end exactly at an episode end, and so do 80.
  Trainer straight(TinyConfig(straight_dir, 139), env);
  straight.Run();
  { Trainer(TinyConfig(split_dir, 79), env).Run(); }
  Trainer resumed(TinyConfig(split_dir, 139), env);
  resumed.Resume();
  resumed.Run();

  EXPECT_EQ(straight.agent().ExportPolicy().data, resumed.agent().ExportPolicy().data);
  const common::CsvTable a = common::ReadCsv(straight_dir / "train.csv");
  const common::CsvTable b = common::ReadCsv(split_dir / "train.csv");
  ASSERT_EQ(a.rows.size(), 7u);
  ASSERT_EQ(b.rows.size(), 7u);
  for (size_t i = 0; i < a.rows.size(); ++i) {
    for (const char* col : {"step", "return", "updates", "total_loss", "pi_loss", "pi_scale"}) {
      EXPECT_EQ(a.rows[i][a.Column(col)], b.rows[i][b.Column(col)]) << col << " row " << i;
    }
  }
  // The split run has one more evaluation: the final one of its first part (step 80), taken
  // after that part's checkpoint, so the continuation does not see it. Every other one matches.
  const common::CsvTable ea = common::ReadCsv(straight_dir / "eval.csv");
  common::CsvTable eb = common::ReadCsv(split_dir / "eval.csv");
  const auto final_of_first_part = std::ranges::find_if(
      eb.rows, [&](const auto& row) { return row[eb.Column("step")] == 80.0; });
  ASSERT_NE(final_of_first_part, eb.rows.end()) << "the first part's final evaluation";
  eb.rows.erase(final_of_first_part);
  ASSERT_EQ(ea.rows.size(), eb.rows.size());
  for (size_t i = 0; i < ea.rows.size(); ++i) {
    EXPECT_EQ(ea.rows[i][ea.Column("step")], eb.rows[i][eb.Column("step")]);
    EXPECT_EQ(ea.rows[i][ea.Column("mean_return")], eb.rows[i][eb.Column("mean_return")]);
  }
  std::filesystem::remove_all(straight_dir);
  std::filesystem::remove_all(split_dir);
}

// Evaluations follow the first episode end after each multiple of eval_freq, and a run whose last
// one lies before the end of its budget evaluates the weights it ends with.
TEST(TrainerTest, ARunEndsWithAnEvaluationOfItsFinalWeights) {
  spdlog::set_level(spdlog::level::warn);
  const auto dir = TempDir("flam_trainer_final_eval");
  PointMass env;                              // 20-step episodes
  Trainer trainer(TinyConfig(dir, 79), env);  // eval_freq 50
  const TrainResult r = trainer.Run();
  std::vector<int64_t> steps;
  for (const auto& e : r.evals) steps.push_back(e.step);
  EXPECT_EQ(steps, (std::vector<int64_t>{0, 60, 80}));
  const common::CsvTable logged = common::ReadCsv(dir / "eval.csv");
  ASSERT_EQ(logged.rows.size(), 3u);
  EXPECT_EQ(logged.rows.back()[logged.Column("step")], 80.0);
  // A run whose budget ends right after an evaluation does not evaluate twice.
  const auto aligned = TempDir("flam_trainer_final_eval_aligned");
  const TrainResult s = Trainer(TinyConfig(aligned, 100), env).Run();
  ASSERT_FALSE(s.evals.empty());
  EXPECT_EQ(s.evals.back().step, 100);
  EXPECT_EQ(s.evals.size(), 3u);  // 0, 60, 100
  // Resuming the finished run runs no step and evaluates its final weights once more.
  Trainer again(TinyConfig(dir, 79), env);
  again.Resume();
  const TrainResult t = again.Run();
  EXPECT_EQ(t.env_steps, 80);
  ASSERT_EQ(t.evals.size(), 1u);
  EXPECT_EQ(t.evals[0].step, 80);
  EXPECT_EQ(common::ReadCsv(dir / "eval.csv").rows.size(), 4u);
  std::filesystem::remove_all(dir);
  std::filesystem::remove_all(aligned);
}

// What an evaluation video sees: the first episode of each round, every step of it in order.
class CountingObserver : public EvalObserver {
 public:
  bool BeginEpisode(int64_t round, int64_t step) override {
    begun.emplace_back(round, step);
    return round != 1;  // the second round declines
  }
  void Frame(int t, double reward, double episode_return) override {
    EXPECT_EQ(t, ++last_t);
    sum += reward;
    EXPECT_DOUBLE_EQ(episode_return, sum);
  }
  void EndEpisode() override {
    lengths.push_back(last_t);
    last_t = 0;
    sum = 0;
  }
  std::vector<std::pair<int64_t, int64_t>> begun;
  std::vector<int> lengths;
  int last_t = 0;
  double sum = 0;
};

TEST(TrainerTest, AnEvalObserverSeesTheFirstEpisodeOfEveryRoundThatItAccepts) {
  spdlog::set_level(spdlog::level::warn);
  const auto dir = TempDir("flam_trainer_eval_observer");
  PointMass env;  // 20-step episodes
  Trainer trainer(TinyConfig(dir, 79), env);
  CountingObserver observer;
  trainer.set_eval_observer(&observer);
  trainer.Run();
  using Begun = std::vector<std::pair<int64_t, int64_t>>;
  EXPECT_EQ(observer.begun, (Begun{{0, 0}, {1, 60}, {2, 80}}));
  EXPECT_EQ(observer.lengths, (std::vector<int>{20, 20}));  // rounds 0 and 2, whole episodes
  std::filesystem::remove_all(dir);
}

// Asks for shutdown (as SIGINT does) at a given step.
class StopAt : public PointMass {
 public:
  explicit StopAt(int step) : stop_(step) {}
  StepResult Step(std::span<const float> action, std::span<float> obs) override {
    if (++steps_ == stop_) common::RequestShutdown();
    return PointMass::Step(action, obs);
  }

 private:
  int stop_;
  int steps_ = 0;
};

TEST(TrainerTest, AShutdownRequestStopsTheRunWithACheckpoint) {
  spdlog::set_level(spdlog::level::warn);
  common::ResetShutdownForTesting();
  const auto dir = TempDir("flam_trainer_stop");
  StopAt env(55);
  TrainLocalConfig c = TinyConfig(dir, 1000);
  c.eval_episodes = 0;  // every Step call is a training step
  Trainer trainer(c, env);
  const TrainResult r = trainer.Run();
  common::ResetShutdownForTesting();
  EXPECT_TRUE(r.interrupted);
  EXPECT_EQ(r.env_steps, 55);
  // The burst at step 40, then steps 41..53; the request during step 54 skips its update.
  EXPECT_EQ(r.updates, 40 + 13);
  // The open third episode (steps 40..54) is dropped; the run resumes at the next episode start.
  c.steps = 60;
  Trainer again(c, env);
  again.Resume();
  EXPECT_EQ(again.agent().num_updates(), trainer.agent().num_updates());
  EXPECT_EQ(again.Run().env_steps, 61);
  std::filesystem::remove_all(dir);
}

// Adds 1 per step to the task reward and reports the sum of the poses as "R_S".
class PlusOne : public EpisodeLabeler {
 public:
  double Label(uint64_t episode, std::span<const float> poses, std::span<const float> task_reward,
               std::span<float> reward) override {
    EXPECT_EQ(poses.size(), task_reward.size() + 1);
    episodes.push_back(episode);
    for (size_t t = 0; t < task_reward.size(); ++t) reward[t] = task_reward[t] + 1.0f;
    double sum = 0;
    for (float p : poses) sum += p;
    return sum;
  }
  std::vector<uint64_t> episodes;
};

TEST(TrainerTest, ALabellerSetsTheTrainingRewardsWhileTheCsvKeepsTheTaskReturn) {
  spdlog::set_level(spdlog::level::warn);
  const auto dir = TempDir("flam_trainer_labeller");
  PointMass env;
  TrainLocalConfig cfg = TinyConfig(dir, 60);
  cfg.eval_episodes = 0;
  Trainer trainer(cfg, env);
  PlusOne labeller;
  trainer.set_labeler(&labeller);
  trainer.Run();
  EXPECT_EQ(labeller.episodes, (std::vector<uint64_t>{0, 1, 2}));
  const common::CsvTable train = common::ReadCsv(dir / "train.csv");
  ASSERT_EQ(train.rows.size(), 3u);
  for (const auto& row : train.rows) {
    // 20 steps of task reward -x^2 < 0; trained on it + 1 per step.
    EXPECT_LT(row[train.Column("return")], 0);
    EXPECT_NEAR(row[train.Column("train_return")], row[train.Column("return")] + 20, 1e-3);
    EXPECT_TRUE(std::isfinite(row[train.Column("stab_return")]));
  }
  std::filesystem::remove_all(dir);
}

TEST(TrainerTest, WithoutALabellerTheStabilizingColumnsAreEmptyAndTheTrainReturnIsTheReturn) {
  spdlog::set_level(spdlog::level::warn);
  const auto dir = TempDir("flam_trainer_nolabeller");
  PointMass env;
  TrainLocalConfig cfg = TinyConfig(dir, 20);
  cfg.eval_episodes = 0;
  Trainer trainer(cfg, env);
  trainer.Run();
  const common::CsvTable train = common::ReadCsv(dir / "train.csv");
  ASSERT_EQ(train.rows.size(), 1u);
  EXPECT_TRUE(std::isnan(train.rows[0][train.Column("stab_return")]));
  EXPECT_DOUBLE_EQ(train.rows[0][train.Column("train_return")],
                   train.rows[0][train.Column("return")]);
  std::filesystem::remove_all(dir);
}

TEST(TrainerTest, ConfigKeysAreTheReferenceNames) {
  TrainLocalConfig c;
  common::LoadConfigFromString(
      c,
      "model_size: 1\nsteps: 5000\nseed_steps: 100\neval_freq: 1000\nbuffer_size: 20000\n"
      "batch_size: 64\nhorizon: 3\nmpc: true\niterations: 4\n");
  EXPECT_EQ(c.agent.model_size, "1");
  EXPECT_EQ(c.steps, 5000);
  EXPECT_EQ(c.seed_steps, 100);
  EXPECT_EQ(c.agent.batch_size, 64);
  EXPECT_EQ(c.agent.iterations, 4);
  EXPECT_THROW(common::LoadConfigFromString(c, "eval_freqq: 3\n"), common::ConfigError);
}

TEST(TrainerTest, ResumeWithoutACheckpointIsAClearError) {
  const auto dir = TempDir("flam_trainer_nockpt");
  PointMass env;
  Trainer t(TinyConfig(dir, 10), env);
  EXPECT_THROW(t.Resume(), std::runtime_error);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace flam::learner
