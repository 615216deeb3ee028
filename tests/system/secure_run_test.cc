// A secure run (docs/security.md) started as a user starts one: deploy/flam up with
// transport.security.enable, Fast DDS learner and reward service, Cyclone actors. It must train
// across the vendors, a participant without the run's certificates must see nothing and reach
// nobody (no status in its monitor, no reader for its hostile samples), and a role killed with -9
// and restarted must take part again with its own identity.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <sstream>

#include "tests/system/system_run.h"

namespace flam::system_test {
namespace {

using namespace std::chrono_literals;

constexpr int kDomain = 129;
constexpr auto kWait = 120s;     // generous: the suite runs beside other jobs on 2 cores
constexpr int kSeedSteps = 300;  // TinyRunYaml's learner.seed_steps

// The --set flags of the run's monitor identity, as deploy/flam gives them to flam-top.
std::vector<std::string> MonitorFlags(const SystemRun& run) {
  const CommandResult r =
      RunCommand({"/bin/bash", "-c",
                  fmt::format("source '{}'; pki_flags '{}' monitor",
                              (SourceDir() / "deploy" / "security" / "pki.sh").string(),
                              (run.run_dir() / "security").string())},
                 30s);
  std::vector<std::string> flags;
  std::istringstream lines(r.output);
  for (std::string line; std::getline(lines, line);) {
    if (!line.empty()) flags.push_back(line);
  }
  return flags;
}

TEST(SecureRunTest, TrainsAcrossVendorsShutsOutAnOutsiderAndSurvivesAKilledRole) {
  SystemRun run("secure", kDomain, TinyRunYaml("transport:\n  security:\n    enable: true\n"));
  const CommandResult up =
      run.Flam("up", {"--actors", "2", "--dds", "fastdds", "--actor-dds", "cyclone"});
  ASSERT_EQ(up.exit_code, 0) << up.output;
  // `status` issues the monitor's identity (what `deploy/flam top` uses).
  ASSERT_EQ(run.Flam("status").exit_code, 0);

  // An outsider's monitor (no certificates) hears no process at all.
  const Snapshot outsider = run.Top(1, 5.0);
  EXPECT_EQ(outsider.alive(), 0u) << outsider.Dump();

  run.set_monitor_flags(MonitorFlags(run));
  std::string last;
  const auto trained = run.WaitFor(
      4,
      [](const Snapshot& s) {
        return s.Metric("learner", 0, "updates") > kSeedSteps &&
               s.Metric("reward", 0, "segments_labelled") > 0 &&
               s.WeightsVersion("actor", 0) >= 2 && s.WeightsVersion("actor", 1) >= 2;
      },
      kWait, &last);
  ASSERT_TRUE(trained.has_value()) << "the secure mixed-vendor run did not train:\n" << last;
  EXPECT_EQ(trained->alive(), 4u) << trained->Dump();

  // Hostile samples from a participant without the run's certificates find no reader.
  for (const auto& [kind, vendor] :
       {std::pair<std::string, std::string>{"hostile-segments", "fastdds"},
        {"far-future-weights", "cyclone"}}) {
    const CommandResult r =
        run.RunTool((BinDir().parent_path() / "tests" / "foreign_publisher").string(),
                    {"--run", run.name(), "--domain", std::to_string(kDomain), "--dds", vendor,
                     "--kind", kind, "--readers", "1"},
                    60s);
    EXPECT_NE(r.exit_code, 0) << kind << " reached a reader of the secure run: " << r.output;
  }
  const auto all_alive = run.WaitFor(
      4, [](const Snapshot& s) { return s.alive() == 4; }, kWait, &last);
  ASSERT_TRUE(all_alive.has_value()) << "a process of the run is gone:\n" << last;
  const Snapshot& after = *all_alive;
  EXPECT_EQ(after.json()["totals"]["rejected"], 0) << "nothing foreign got in:\n" << after.Dump();
  EXPECT_LT(after.WeightsVersion("actor", 0), 1'000'000) << after.Dump();

  // kill -9 of the reward service and a plain restart of its role: it comes back with its own
  // identity, and labelling and training go on.
  const double labelled_before = after.Metric("reward", 0, "segments_labelled");
  const int64_t version_before = after.WeightsVersion("actor", 0);
  ASSERT_TRUE(run.Kill9("reward-0"));
  const CommandResult restart = run.Flam("up", {"--roles", "reward"});
  ASSERT_EQ(restart.exit_code, 0) << restart.output;
  const int new_pid = run.Pid("reward-0");
  ASSERT_GT(new_pid, 0);
  const auto resumed = run.WaitFor(
      4,
      [&](const Snapshot& s) {
        // The new process's own status (its pid), labelling anew.
        const auto* reward = s.Process("reward", 0);
        return reward != nullptr && reward->value("pid", 0) == new_pid && s.Alive("reward", 0) &&
               s.Metric("reward", 0, "segments_labelled") > 2 &&
               s.WeightsVersion("actor", 0) > version_before + 1;
      },
      kWait, &last);
  ASSERT_TRUE(resumed.has_value())
      << "after the restart (labelled before: " << labelled_before << "):\n"
      << last;

  const CommandResult down = run.Flam("down");
  EXPECT_EQ(down.exit_code, 0) << down.output;
}

}  // namespace
}  // namespace flam::system_test
