// deploy/flam's bookkeeping with stand-in executables (shell scripts that record their arguments
// and wait; no DDS): `scale` after `up --actor-id-base K` numbers actors from K, an empty --set
// list passes no --set, and a stopped actor's id is reused by the next `scale`; and how it
// protects a run: bad run names, flags and configs start nothing, a process that dies at once fails
// `up` without changing the run's saved settings, a run with checkpoints resumes unless --fresh;
// `run` evaluates the final weights against random actions once the learner's budget is spent.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include "tests/learner/service/test_dir.h"
#include "tests/system/system_run.h"

namespace flam::system_test {
namespace {

using namespace std::chrono_literals;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::Not;
namespace fs = std::filesystem;

class LauncherTest : public ::testing::Test {
 protected:
  LauncherTest() : tmp_("flam-launcher") {
    fs::create_directories(tmp_.path() / "bin");
    for (const std::string exe : {"flam-actor", "flam-learner", "flam-reward", "flam-env"}) {
      const fs::path stub = tmp_.path() / "bin" / exe;
      // --print-config: accepts (or, when $0.reject exists, rejects) the configuration, prints
      // $0.dump if it exists and exits. Otherwise records its arguments (one per line; renamed
      // into place when complete), exits at once when $0.die exists, prints $0.say if it exists,
      // and then exits (flam-env, or an actor with --eval) or waits until SIGTERM ends the sleep.
      std::ofstream(stub)
          << "#!/bin/sh\nfor a in \"$@\"; do\n  if [ \"$a\" = --print-config ]; then\n"
             "    if [ -e \"$0.reject\" ]; then echo \"[error] error: config key 'x': bad\" >&2; "
             "exit 1; fi\n    [ -e \"$0.dump\" ] && cat \"$0.dump\"\n    exit 0\n  fi\ndone\n"
             "for a in \"$@\"; do echo \"$a\"; done > \"$0.$$.tmp\"\n"
             "mv \"$0.$$.tmp\" \"$0.$$.args\"\n[ -e \"$0.die\" ] && exit 3\n"
             "[ -e \"$0.say\" ] && cat \"$0.say\"\ncase \"$0\" in *flam-env) exit 0 ;; esac\n"
             "for a in \"$@\"; do [ \"$a\" = --eval ] && exit 0; done\nexec sleep 600\n";
      fs::permissions(stub, fs::perms::owner_all);
    }
  }
  ~LauncherTest() override { Flam("down", {"--timeout", "10"}); }

  CommandResult Flam(const std::string& command, const std::vector<std::string>& args = {}) {
    std::vector<std::string> argv = {"/usr/bin/env",
                                     "FLAM_BIN=" + (tmp_.path() / "bin").string(),
                                     "FLAM_RUNS=" + (tmp_.path() / "runs").string(),
                                     (SourceDir() / "deploy" / "flam").string(),
                                     command,
                                     "--run",
                                     "launcher"};
    argv.insert(argv.end(), args.begin(), args.end());
    return RunCommand(argv, 60s);
  }

  // The processes with a pid file, sorted.
  std::vector<std::string> PidFiles() const {
    std::vector<std::string> names;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(tmp_.path() / "runs" / "launcher" / "pids", ec)) {
      names.push_back(e.path().stem().string());
    }
    std::sort(names.begin(), names.end());
    return names;
  }

  // The argument files of `exe` so far.
  std::vector<fs::path> ArgFiles(const std::string& exe) const {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(tmp_.path() / "bin")) {
      const std::string name = e.path().filename().string();
      if (name.starts_with(exe + ".") && name.ends_with(".args")) files.push_back(e.path());
    }
    return files;
  }

  // The arguments of the `n` processes of `exe` started so far, concatenated, once all of them
  // recorded theirs (waits on inotify for the files, at most 30 s).
  std::string Args(const std::string& exe, size_t n) const {
    const int fd = inotify_init1(IN_CLOEXEC);
    inotify_add_watch(fd, (tmp_.path() / "bin").c_str(), IN_MOVED_TO);
    const auto deadline = std::chrono::steady_clock::now() + 30s;
    while (ArgFiles(exe).size() < n && std::chrono::steady_clock::now() < deadline) {
      pollfd p{fd, POLLIN, 0};
      if (poll(&p, 1, 1000) > 0) {
        char events[4096];
        if (read(fd, events, sizeof events) < 0) break;
      }
    }
    close(fd);
    std::string all;
    for (const fs::path& file : ArgFiles(exe)) {
      {
        std::ifstream in(file);
        std::stringstream ss;
        ss << in.rdbuf();
        all += ss.str();
      }
    }
    return all;
  }

  flam::testing::TestDir tmp_;
};

TEST_F(LauncherTest, ScaleNumbersActorsFromTheIdBaseUpWasGiven) {
  const CommandResult up =
      Flam("up", {"--roles", "actors", "--actors", "0", "--actor-id-base", "8"});
  ASSERT_EQ(up.exit_code, 0) << up.output;
  EXPECT_TRUE(PidFiles().empty());
  const CommandResult two = Flam("scale", {"--actors", "2"});
  ASSERT_EQ(two.exit_code, 0) << two.output;
  EXPECT_THAT(PidFiles(), ElementsAre("actor-8", "actor-9"));
  const CommandResult one = Flam("scale", {"--actors", "1"});
  ASSERT_EQ(one.exit_code, 0) << one.output;
  EXPECT_THAT(PidFiles(), ElementsAre("actor-8")) << "the highest id stops first";
  const CommandResult again = Flam("scale", {"--actors", "2"});
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_THAT(PidFiles(), ElementsAre("actor-8", "actor-9"));
  const std::string args = Args("flam-actor", 3);
  EXPECT_THAT(args, Not(HasSubstr("--set"))) << "no --set was given to up";
  EXPECT_THAT(args, HasSubstr("--actor-id\n9\n"));
}

TEST_F(LauncherTest, EverySetOfUpReachesActorsStartedLaterByScale) {
  const CommandResult up = Flam("up", {"--roles", "actors", "--actors", "1", "--set",
                                       "actor.envs=2", "--set", "learner.steps=5"});
  ASSERT_EQ(up.exit_code, 0) << up.output;
  const CommandResult scale = Flam("scale", {"--actors", "2"});
  ASSERT_EQ(scale.exit_code, 0) << scale.output;
  EXPECT_THAT(PidFiles(), ElementsAre("actor-0", "actor-1"));
  const std::string args = Args("flam-actor", 2);
  EXPECT_THAT(args, HasSubstr("--actor-id\n1\n"));
  // Both actors got both overrides, in order.
  size_t count = 0;
  for (size_t at = args.find("--set\nactor.envs=2\n--set\nlearner.steps=5\n");
       at != std::string::npos;
       at = args.find("--set\nactor.envs=2\n--set\nlearner.steps=5\n", at + 1)) {
    ++count;
  }
  EXPECT_EQ(count, 2u) << args;
}

TEST_F(LauncherTest, UpAgainRestartsARoleWithTheRunsSettings) {
  const auto config = tmp_.path() / "run.yaml";
  std::ofstream(config) << "run: {task: h1-walk-v0}\n";
  const CommandResult up =
      Flam("up", {"--roles", "reward", "--rewards", "2", "--config", config.string(), "--dds",
                  "cyclone", "--domain", "7", "--set", "reward.workers=2"});
  ASSERT_EQ(up.exit_code, 0) << up.output;
  EXPECT_THAT(PidFiles(), ElementsAre("reward-0", "reward-1"));
  ASSERT_THAT(Args("flam-reward", 2), HasSubstr("--shard\n1/2\n"));
  // reward-1 dies; `up --roles reward` alone brings it back as shard 1 of 2 of the same run.
  std::ifstream pid_file(tmp_.path() / "runs" / "launcher" / "pids" / "reward-1.pid");
  int pid = -1;
  ASSERT_TRUE(pid_file >> pid);
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  const CommandResult again = Flam("up", {"--roles", "reward"});
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_THAT(again.output, HasSubstr("reward-0 already running"));
  EXPECT_THAT(again.output, HasSubstr("started reward-1"));
  const std::string args = Args("flam-reward", 3);
  const std::string expected = "--run\nlauncher\n--config\n" + config.string() +
                               "\n--dds\ncyclone\n--domain\n7\n--set\nreward.workers=2\n"
                               "--shard\n1/2\n";
  size_t count = 0;
  for (size_t at = args.find(expected); at != std::string::npos; at = args.find(expected, at + 1)) {
    ++count;
  }
  EXPECT_EQ(count, 2u) << "the first and the restarted reward-1:\n" << args;
}

TEST_F(LauncherTest, BadRunNamesFlagsAndConfigsStartNothing) {
  const fs::path runs = tmp_.path() / "runs";
  for (const std::string name : {"..", ".", "../elsewhere", ".hidden", "a/b"}) {
    const CommandResult r = RunCommand(
        {"/usr/bin/env", "FLAM_BIN=" + (tmp_.path() / "bin").string(), "FLAM_RUNS=" + runs.string(),
         (SourceDir() / "deploy" / "flam").string(), "up", "--run", name},
        60s);
    EXPECT_NE(r.exit_code, 0) << name;
    EXPECT_THAT(r.output, HasSubstr("run name")) << name;
  }
  EXPECT_FALSE(fs::exists(tmp_.path() / "launch.env"));
  EXPECT_FALSE(fs::exists(runs));
  const CommandResult no_value = Flam("up", {"--roles"});
  EXPECT_NE(no_value.exit_code, 0);
  EXPECT_THAT(no_value.output, HasSubstr("option --roles needs a value"));
  const CommandResult missing = Flam("up", {"--config", "/nonexistent/run.yaml"});
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_THAT(missing.output, HasSubstr("config file '/nonexistent/run.yaml' not found"));
  EXPECT_THAT(missing.output, Not(HasSubstr("started")));
  // A process that rejects the configuration: nothing starts at all.
  std::ofstream(tmp_.path() / "bin" / "flam-reward.reject") << "1\n";
  const CommandResult rejected = Flam("up");
  EXPECT_NE(rejected.exit_code, 0);
  EXPECT_THAT(rejected.output, HasSubstr("flam-reward rejects the configuration, nothing started"));
  EXPECT_THAT(rejected.output, HasSubstr("config key 'x'"));
  EXPECT_TRUE(PidFiles().empty());
  EXPECT_TRUE(ArgFiles("flam-learner").empty());
}

TEST_F(LauncherTest, AProcessThatDiesAtOnceFailsUpAndKeepsTheRunsSettings) {
  const CommandResult up = Flam("up", {"--roles", "reward", "--set", "reward.workers=1"});
  ASSERT_EQ(up.exit_code, 0) << up.output;
  const fs::path env = tmp_.path() / "runs" / "launcher" / "launch.env";
  std::stringstream before;
  before << std::ifstream(env).rdbuf();
  std::ofstream(tmp_.path() / "bin" / "flam-actor.die") << "1\n";
  const CommandResult bad = Flam("up", {"--roles", "actors", "--actors", "2", "--set", "a=1"});
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_THAT(bad.output, HasSubstr("exited right after it started"));
  EXPECT_THAT(PidFiles(), ElementsAre("reward-0")) << "the actors it started are gone";
  std::stringstream after;
  after << std::ifstream(env).rdbuf();
  EXPECT_EQ(after.str(), before.str()) << "a failed up leaves launch.env as it was";
  EXPECT_FALSE(fs::exists(env.string() + ".new"));
}

TEST_F(LauncherTest, ARunWithCheckpointsResumesUnlessFresh) {
  const fs::path learner = tmp_.path() / "runs" / "launcher" / "learner";
  fs::create_directories(learner / "checkpoints" / "checkpoint-000003");
  const CommandResult up = Flam("up", {"--roles", "learner"});
  ASSERT_EQ(up.exit_code, 0) << up.output;
  EXPECT_THAT(up.output, HasSubstr("resumes from the newest"));
  EXPECT_THAT(Args("flam-learner", 1), HasSubstr("--resume\n"));
  ASSERT_EQ(Flam("down", {"--timeout", "10"}).exit_code, 0);
  const CommandResult fresh = Flam("up", {"--roles", "learner", "--fresh"});
  ASSERT_EQ(fresh.exit_code, 0) << fresh.output;
  EXPECT_THAT(fresh.output, HasSubstr("--fresh: the learner starts from scratch"));
  const auto all = Args("flam-learner", 2);
  EXPECT_EQ(all.find("--resume"), all.rfind("--resume")) << "only the first start resumed";
  // The old state is kept aside, not deleted.
  bool kept = false;
  for (const auto& e : fs::directory_iterator(learner.parent_path())) {
    kept |= e.path().filename().string().starts_with("learner.before-") &&
            fs::exists(e.path() / "checkpoints" / "checkpoint-000003");
  }
  EXPECT_TRUE(kept);
  EXPECT_NE(Flam("up", {"--resume", "--fresh"}).exit_code, 0);
}

TEST_F(LauncherTest, RunEvaluatesTheFinalWeightsAgainstRandomActions) {
  const fs::path bin = tmp_.path() / "bin";
  // What the real processes print: the learner once its budget is spent (learner.linger), the
  // evaluation actor and flam-env at the end.
  std::ofstream(bin / "flam-learner.say")
      << "[info] learner 0: budget spent; the final weights (version 7) stay published until the "
         "learner is stopped\n";
  std::ofstream(bin / "flam-actor.say")
      << "[info] actor 100000: evaluation video /runs/launcher/videos/step-004200.mp4 (9.5 s of "
         "rendering so far)\n"
      << "[info] actor 100000: evaluation with weights version 7: mean task return 50.00 +- 5.00 "
         "over 10 episodes\n";
  std::ofstream(bin / "flam-env.say")
      << R"({"summary":true,"task":"h1-stand-v0","policy":"random","episodes":10,)"
      << R"("mean_return":15.5,"std_return":3.0})"
      << "\n";
  std::ofstream(bin / "flam-actor.dump") << "run:\n  task: h1-stand-v0\n  seed: 3\nactor:\n"
                                         << "  assets_dir: \"\"\n  max_steps_per_s: 8\n";
  const CommandResult run = Flam("run", {"--actors", "2", "--eval-episodes", "10"});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_THAT(Args("flam-learner", 1), HasSubstr("learner.linger=true\n"));
  EXPECT_THAT(run.output, HasSubstr("learned weights (version 7, mppi):"));
  EXPECT_THAT(run.output, HasSubstr("50.00 +- 5.00"));
  EXPECT_THAT(run.output, HasSubstr("15.50 +- 3.00"));
  // (50 - 15.5) / sqrt((25 + 9) / 10) = 18.7 standard errors.
  EXPECT_THAT(run.output, HasSubstr("+34.50 (18.7 standard errors): the learned policy beats"));
  // The evaluation actor is one more actor, unpaced and planning; the random baseline plays the
  // run's task with the run's seed.
  const std::string actors = Args("flam-actor", 3);
  EXPECT_THAT(actors, HasSubstr("--eval\n--episodes\n10\n"));
  EXPECT_THAT(actors, HasSubstr("actor.acting=mppi\n"));
  EXPECT_THAT(actors, HasSubstr("actor.max_steps_per_s=0\n"));
  // It records the first evaluation episode, and the run says where the video is.
  EXPECT_THAT(actors, HasSubstr("actor.video_dir=" +
                                (tmp_.path() / "runs" / "launcher" / "videos").string() + "\n"));
  EXPECT_THAT(actors, HasSubstr("actor.video_episodes=1\n"));
  EXPECT_THAT(run.output,
              HasSubstr("video of an evaluation episode: /runs/launcher/videos/step-004200.mp4"));
  const std::string env = Args("flam-env", 1);
  EXPECT_THAT(env, HasSubstr("--task\nh1-stand-v0\n--policy\nrandom\n--episodes\n10\n--seed\n3\n"));
  std::stringstream json;
  json << std::ifstream(tmp_.path() / "runs" / "launcher" / "evaluation.json").rdbuf();
  EXPECT_THAT(json.str(), HasSubstr(R"("learned_mean":50.00)"));
  EXPECT_THAT(json.str(), HasSubstr(R"("random_mean":15.5)"));
  EXPECT_TRUE(PidFiles().empty()) << "run stops every process it started";
}

}  // namespace
}  // namespace flam::system_test
