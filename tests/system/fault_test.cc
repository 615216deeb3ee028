// Faults, each in a run of its own started by the launcher (tiny model, loopback):
//  - kill -9 the reward service and restart it: no segment is lost and none is trained on twice,
//    which the learner's ingest counters prove (no gaps; segments received minus duplicates equals
//    what the actors sent). The premise is the writers' history bound: a restarted reader recovers
//    the newest kSegmentHistory = 64 segments per actor (transport/topics.h), so each actor
//    must publish fewer than that while no reward service reads;
//  - a mixed-vendor run (actors on Cyclone DDS, reward service and learner on Fast DDS) whose
//    learner is killed with -9 and restarted with --resume: updates, weights version and replay
//    size continue from the checkpoint, and the actors take the resumed learner's weights;
//  - the learner killed with -9 at random times ten times over with its actors running, each time
//    restarted by a plain `deploy/flam up --roles learner` (which resumes): every env step the
//    actors sent is ingested exactly once (gaps 0), and log.csv has each episode once, in order;
//  - a learner whose run folder is on a tiny filesystem (a tmpfs the test mounts; root only):
//    when a checkpoint no longer fits it stops with one error line naming the cause and the free
//    space, exits 1 (not an abort), keeps its last checkpoint intact and leaves no temporary files.
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>
#include <random>
#include <regex>
#include <set>
#include <sstream>
#include <thread>

#include "learner/service/checkpoint_store.h"
#include "tests/system/system_run.h"

namespace flam::system_test {
namespace {

using namespace std::chrono_literals;

constexpr auto kWait = 120s;
constexpr int kSeedSteps = 300;      // TinyRunYaml's learner.seed_steps
constexpr int kSegmentHistory = 64;  // transport/topics.h

bool Trained(const Snapshot& s) {
  return s.Metric("learner", 0, "updates") > kSeedSteps && s.WeightsVersion("actor", 0) >= 2 &&
         s.WeightsVersion("actor", 1) >= 2;
}

// The numbers of the last line of `log` that matches `pattern`, or empty.
std::vector<std::string> LastMatch(const std::string& log, const std::regex& pattern) {
  std::vector<std::string> out;
  for (auto it = std::sregex_iterator(log.begin(), log.end(), pattern);
       it != std::sregex_iterator(); ++it) {
    out.assign((*it).begin() + 1, (*it).end());
  }
  return out;
}

std::string CmdlineOf(int pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/cmdline");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string s = ss.str();
  std::replace(s.begin(), s.end(), '\0', ' ');
  return s;
}

TEST(FaultTest, KilledRewardServiceLosesNoSegmentAndNoneIsTrainedTwice) {
  SystemRun run("reward-kill", 122, TinyRunYaml());
  const CommandResult up = run.Flam("up", {"--actors", "2"});
  ASSERT_EQ(up.exit_code, 0) << up.output;
  std::string last;
  const auto trained = run.WaitFor(4, Trained, kWait, &last);
  ASSERT_TRUE(trained.has_value()) << "the run never got past its seed burst:\n" << last;
  const double sent0 = trained->Metric("actor", 0, "segments_sent");
  const double sent1 = trained->Metric("actor", 1, "segments_sent");

  ASSERT_TRUE(run.Kill9("reward-0"));
  // The actors go on publishing into their writers' history while no reward service reads (after
  // the killed one's lease ran out, transport.lease_ms).
  const auto published = run.WaitFor(
      3,
      [&](const Snapshot& s) {
        return !s.Alive("reward", 0) && s.Metric("actor", 0, "segments_sent") >= sent0 + 3 &&
               s.Metric("actor", 1, "segments_sent") >= sent1 + 3;
      },
      kWait, &last);
  ASSERT_TRUE(published.has_value()) << "the actors stopped publishing:\n" << last;
  const CommandResult restart = run.Flam("up", {"--roles", "reward"});
  ASSERT_EQ(restart.exit_code, 0) << restart.output;
  const auto relabelled = run.WaitFor(
      4, [&](const Snapshot& s) { return s.Metric("learner", 0, "duplicates", 0) >= 1; }, kWait,
      &last);
  ASSERT_TRUE(relabelled.has_value())
      << "the restarted reward service re-sent nothing from the actors' history:\n"
      << last;
  for (uint32_t actor : {0u, 1u}) {
    const double outage =
        relabelled->Metric("actor", actor, "segments_sent") - (actor == 0 ? sent0 : sent1);
    ASSERT_LT(outage, kSegmentHistory - 16)
        << "premise: actor " << actor << " published more segments during the outage than its "
        << "writer's history keeps for a restarted reader";
  }

  // Stop the actors (they flush their last segments and wait for acknowledgments), then let the
  // learner take everything that is still on its way.
  const CommandResult scale = run.Flam("scale", {"--actors", "0"});
  ASSERT_EQ(scale.exit_code, 0) << scale.output;
  const std::regex stopped(
      R"(stopped after \d+ env steps, \d+ episodes, (\d+) segments sent \((\d+) dropped\))");
  double sent = 0;
  for (const std::string actor : {"actor-0", "actor-1"}) {
    const auto m = LastMatch(run.Log(actor), stopped);
    ASSERT_EQ(m.size(), 2u) << run.Log(actor);
    sent += std::stod(m[0]);
    EXPECT_EQ(m[1], "0") << actor << " dropped segments at shutdown";
  }
  const auto drained = run.WaitFor(
      2,
      [&](const Snapshot& s) {
        return s.Metric("learner", 0, "segments_in") - s.Metric("learner", 0, "duplicates") >= sent;
      },
      kWait, &last);
  ASSERT_TRUE(drained.has_value()) << sent << " segments were sent, the learner has fewer:\n"
                                   << last;
  EXPECT_EQ(
      drained->Metric("learner", 0, "segments_in") - drained->Metric("learner", 0, "duplicates"),
      sent)
      << "every segment an actor sent was trained on exactly once:\n"
      << drained->Dump();
  EXPECT_EQ(drained->Metric("learner", 0, "gaps"), 0) << drained->Dump();
  EXPECT_GE(drained->Metric("learner", 0, "duplicates"), 1) << drained->Dump();
  EXPECT_EQ(drained->Process("learner", 0)->value("rejected", -1.0), 0) << drained->Dump();
}

TEST(FaultTest, MixedVendorRunResumesAKilledLearnerFromItsCheckpoint) {
  SystemRun run("learner-kill", 123, TinyRunYaml());
  const std::vector<std::string> options = {"--actor-dds", "cyclone", "--set",
                                            "learner.checkpoint_minutes=0.1"};
  std::vector<std::string> up_args = {"--actors", "2"};
  up_args.insert(up_args.end(), options.begin(), options.end());
  const CommandResult up = run.Flam("up", up_args);
  ASSERT_EQ(up.exit_code, 0) << up.output;

  std::string last;
  const std::regex checkpoint(
      R"(checkpoint (\S+) \((\d+) updates, (\d+) env steps, weights version (\d+)\))");
  const auto trained = run.WaitFor(
      4,
      [&](const Snapshot& s) {
        return Trained(s) && !LastMatch(run.Log("learner"), checkpoint).empty() &&
               std::stoll(LastMatch(run.Log("learner"), checkpoint)[1]) > kSeedSteps;
      },
      kWait, &last);
  ASSERT_TRUE(trained.has_value()) << "no trained checkpoint in a mixed-vendor run:\n" << last;
  for (const std::string actor : {"actor-0", "actor-1"}) {
    EXPECT_NE(CmdlineOf(run.Pid(actor)).find("--dds cyclone"), std::string::npos) << actor;
  }
  for (const std::string other : {"learner", "reward-0"}) {
    EXPECT_EQ(CmdlineOf(run.Pid(other)).find("cyclone"), std::string::npos)
        << other << " must stay on Fast DDS (the run file's transport.dds)";
  }
  const int64_t actors_version =
      std::max(trained->WeightsVersion("actor", 0), trained->WeightsVersion("actor", 1));

  ASSERT_TRUE(run.Kill9("learner"));
  // The checkpoints the killed learner logged, by directory.
  const std::string killed_log = run.Log("learner");
  std::vector<std::string> up_again = {"--roles", "learner", "--resume"};
  up_again.insert(up_again.end(), options.begin(), options.end());
  const CommandResult restart = run.Flam("up", up_again);
  ASSERT_EQ(restart.exit_code, 0) << restart.output;

  const std::regex resumed(
      R"(resumed from (\S+): (\d+) updates, (\d+) env steps ingested, weights version (\d+), (\d+) transitions)");
  const auto back = run.WaitFor(
      4,
      [&](const Snapshot& s) {
        const auto r = LastMatch(run.Log("learner"), resumed);
        return !r.empty() && s.Metric("learner", 0, "updates") > std::stod(r[1]) + 20 &&
               s.WeightsVersion("actor", 0) > actors_version &&
               s.WeightsVersion("actor", 1) > actors_version;
      },
      kWait, &last);
  ASSERT_TRUE(back.has_value()) << "the resumed learner did not take the run on:\n"
                                << restart.output << last;
  const auto r = LastMatch(run.Log("learner"), resumed);
  // The checkpoint it resumed from, as the killed learner logged it when writing it.
  std::vector<std::string> written;
  for (auto it = std::sregex_iterator(killed_log.begin(), killed_log.end(), checkpoint);
       it != std::sregex_iterator(); ++it) {
    if ((*it)[1] == r[0]) written.assign((*it).begin() + 1, (*it).end());
  }
  ASSERT_EQ(written.size(), 4u) << "resumed from " << r[0] << ", which the killed learner never "
                                << "logged as written:\n"
                                << killed_log;
  EXPECT_EQ(r[1], written[1]) << "updates continue from the checkpoint";
  EXPECT_EQ(r[2], written[2]) << "ingested env steps continue from the checkpoint";
  EXPECT_EQ(r[3], written[3]) << "the weights version continues from the checkpoint";
  EXPECT_GT(std::stoll(r[4]), 0) << "the replay buffer came back empty";
  EXPECT_GE(back->Metric("learner", 0, "replay_size"), std::stod(r[4]))
      << "replay size continues from the checkpoint";
  // Versions published after that checkpoint are what the actors held; the resumed learner
  // continues above them, so that the actors take its weights at once.
  const auto after =
      LastMatch(run.Log("learner"), std::regex(R"(weights versions continue after (\d+))"));
  const int64_t continued = after.empty() ? std::stoll(r[3]) : std::stoll(after[0]);
  EXPECT_GE(continued, actors_version) << run.Log("learner");
  EXPECT_GT(back->WeightsVersion("learner", 0), continued);
}

TEST(FaultTest, TenKillsOfTheLearnerLoseNoStepAndLogNoEpisodeTwice) {
  SystemRun run("learner-loop", 128, TinyRunYaml());
  const std::vector<std::string> every_3s = {"--set", "learner.checkpoint_minutes=0.05"};
  std::vector<std::string> up_args = {"--actors", "2"};
  up_args.insert(up_args.end(), every_3s.begin(), every_3s.end());
  const CommandResult up = run.Flam("up", up_args);
  ASSERT_EQ(up.exit_code, 0) << up.output;
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> delay_s(0.5, 4.0);
  std::string last;
  double updates_before = 0;
  for (int kill = 0; kill < 10; ++kill) {
    // The learner is back and working (updates beyond those it resumed with).
    const auto working = run.WaitFor(
        4,
        [&](const Snapshot& s) { return s.Metric("learner", 0, "updates") > updates_before + 5; },
        kWait, &last);
    ASSERT_TRUE(working.has_value()) << "kill " << kill << ": the learner did not work:\n" << last;
    std::this_thread::sleep_for(std::chrono::duration<double>(delay_s(rng)));
    updates_before = run.Top(4).Metric("learner", 0, "updates", updates_before);
    ASSERT_TRUE(run.Kill9("learner")) << "kill " << kill;
    std::vector<std::string> again = {"--roles", "learner"};  // resumes: the run has checkpoints
    again.insert(again.end(), every_3s.begin(), every_3s.end());
    const CommandResult restart = run.Flam("up", again);
    ASSERT_EQ(restart.exit_code, 0) << "kill " << kill << ":\n" << restart.output;
    ASSERT_NE(restart.output.find("resumes from the newest"), std::string::npos) << restart.output;
    updates_before = 0;  // whatever it resumed with; it must make progress from there
  }
  // The actors stop (publishing their running episodes), and the learner must end up with every
  // env step they took.
  ASSERT_EQ(run.Flam("scale", {"--actors", "0"}).exit_code, 0);
  const std::regex stopped(R"(actor (\d+): stopped after (\d+) env steps)");
  double sent = 0;
  for (const std::string actor : {"actor-0", "actor-1"}) {
    const auto m = LastMatch(run.Log(actor), stopped);
    ASSERT_FALSE(m.empty()) << run.Log(actor);
    sent += std::stod(m[1]);
  }
  const auto all_in = run.WaitFor(
      2, [&](const Snapshot& s) { return s.Metric("learner", 0, "env_steps_ingested") >= sent; },
      kWait, &last);
  ASSERT_TRUE(all_in.has_value()) << "the learner did not get all " << sent
                                  << " env steps the actors sent:\n"
                                  << last;
  EXPECT_EQ(all_in->Metric("learner", 0, "env_steps_ingested"), sent) << "nothing twice";
  EXPECT_EQ(all_in->Metric("learner", 0, "gaps"), 0) << "no episode lost a piece";
  ASSERT_EQ(run.Flam("down", {"--timeout", "30"}).exit_code, 0);
  // log.csv: every episode once, env_steps never going back.
  std::ifstream csv(run.run_dir() / "learner" / "log.csv");
  std::string line;
  std::getline(csv, line);
  std::set<std::pair<std::string, std::string>> episodes;
  double previous_steps = -1;
  int rows = 0;
  while (std::getline(csv, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    ASSERT_GE(cells.size(), 4u) << line;
    EXPECT_TRUE(episodes.insert({cells[2], cells[3]}).second) << "logged twice: " << line;
    EXPECT_GE(std::stod(cells[0]), previous_steps) << "env_steps went back: " << line;
    previous_steps = std::stod(cells[0]);
    ++rows;
  }
  EXPECT_GT(rows, 5);
  std::cout << "10 kills: " << sent << " env steps sent, all ingested once; " << rows
            << " episodes logged\n";
}

TEST(FaultTest, ALearnerOnAFullDiskStopsWithOneErrorAndKeepsItsCheckpoint) {
  if (geteuid() != 0) GTEST_SKIP() << "mounting the tiny tmpfs needs root";
  SystemRun run("disk-full", 127, TinyRunYaml());
  const std::filesystem::path learner_dir = run.run_dir() / "learner";
  std::filesystem::create_directories(learner_dir);
  if (mount("tmpfs", learner_dir.c_str(), "tmpfs", 0, "size=16m") != 0) {
    GTEST_SKIP() << "cannot mount a tmpfs here: " << std::strerror(errno);
  }
  struct Unmount {
    std::filesystem::path dir;
    ~Unmount() { umount2(dir.c_str(), MNT_DETACH); }
  } unmount{learner_dir};
  const CommandResult up = run.Flam("up", {"--roles", "reward,actors", "--actors", "2"});
  ASSERT_EQ(up.exit_code, 0) << up.output;
  // Once the first checkpoint is complete, another file fills the disk up to 150 KB, less than
  // one agent.pt (about 450 KB): the next checkpoint meets a full disk, however much data the
  // learner had by then.
  std::atomic<bool> filled = false;
  std::thread filler([&] {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(200);
    while (!std::filesystem::exists(learner_dir / "checkpoints" / "checkpoint-000001") &&
           std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    std::ofstream out(learner_dir / "filler", std::ios::binary);
    const std::string chunk(16 * 1024, 'x');
    while (std::filesystem::space(learner_dir).available > 150 * 1024 + chunk.size() &&
           out.write(chunk.data(), static_cast<std::streamsize>(chunk.size())) && out.flush()) {
    }
    filled = true;
  });
  struct Join {
    std::thread& t;
    ~Join() {
      if (t.joinable()) t.join();
    }
  } join{filler};
  const CommandResult learner = RunCommand(
      {(BinDir() / "flam-learner").string(), "--run", run.name(), "--config", run.config().string(),
       "--domain", std::to_string(run.domain()), "--run-dir", learner_dir.string(), "--set",
       "learner.checkpoint_minutes=0.05", "--set", "learner.checkpoint_retries=0"},
      std::chrono::seconds(240));
  filler.join();
  ASSERT_TRUE(filled) << "the first checkpoint never appeared:\n" << learner.output;
  EXPECT_EQ(learner.exit_code, 1) << learner.output;
  EXPECT_EQ(learner.output.find("terminate called"), std::string::npos) << learner.output;
  size_t errors = 0;
  std::string error_line;
  std::istringstream lines(learner.output);
  for (std::string line; std::getline(lines, line);) {
    if (line.find("error:") != std::string::npos) {
      ++errors;
      error_line = line;
    }
  }
  EXPECT_EQ(errors, 1u) << learner.output;
  EXPECT_NE(error_line.find("No space left on device"), std::string::npos) << error_line;
  EXPECT_NE(error_line.find("MB free there"), std::string::npos) << error_line;
  // The checkpoints before the disk filled are intact; nothing half-written is left.
  const learner::CheckpointStore store(learner_dir, 2);
  ASSERT_TRUE(store.Newest().has_value()) << learner.output;
  EXPECT_EQ(store.NewestIntact(), store.Newest());
  for (const auto& e : std::filesystem::directory_iterator(learner_dir / "checkpoints")) {
    EXPECT_NE(e.path().extension(), ".tmp") << e.path();
  }
}

}  // namespace
}  // namespace flam::system_test
