// The whole system on loopback, started by the launcher: `deploy/flam up` with 2 actors, the real
// reward service and a learner with a tiny model. One run serves three checks:
//  1. end to end: segments reach the reward service, labelled segments reach the learner, updates
//     run, every actor's weights version rises, and flam-top reports all four processes;
//  2. bad input: a foreign process publishes garbage segments, a segment of an unknown task and
//     weights of the wrong shape, and then what a hostile member could write: finite but huge
//     observations (to the reward service and straight to the learner), a segment longer than l_s,
//     labelled rewards that are not Eq. 7 of their own fields, weights from a learner id nobody
//     started and a far-future version under the run's learner id, segments and labelled segments
//     of 8 actor ids the run did not admit; each is rejected, counted under its reason, visible in
//     `flam-top --once --json`, and the run goes on (updates, weights versions rising, every
//     process alive); 2,000 statuses of invented processes leave flam-top showing the run's own
//     four, alive, with the invented ones marked;
//  3. kill -9 one actor: the run goes on; the restarted actor gets the newest weights within 2 s of
//     subscribing and the learner accepts its segments (new episodes of that actor in log.csv).
#include <gtest/gtest.h>

#include <regex>
#include <thread>

#include "common/csv.h"
#include "tests/system/system_run.h"

namespace flam::system_test {
namespace {

using namespace std::chrono_literals;

constexpr int kDomain = 121;
constexpr auto kWait = 120s;     // generous: the suite runs beside other jobs on 2 cores
constexpr int kSeedSteps = 300;  // TinyRunYaml's learner.seed_steps

// Every process trains or acts with learned weights: past the seed burst, actors running.
bool Trained(const Snapshot& s, int64_t min_actor_version) {
  return s.Metric("learner", 0, "updates") > kSeedSteps && s.Alive("reward", 0) &&
         s.Metric("reward", 0, "segments_in") > 0 && s.Metric("learner", 0, "segments_in") > 0 &&
         s.WeightsVersion("actor", 0) >= min_actor_version &&
         s.WeightsVersion("actor", 1) >= min_actor_version;
}

// The learner, the reward service and both actors alive, and nobody else counted alive.
bool FourAlive(const Snapshot& s) {
  return s.alive() == 4 && s.Alive("learner", 0) && s.Alive("reward", 0) && s.Alive("actor", 0) &&
         s.Alive("actor", 1);
}

// The same, each named when missing. The snapshots it checks are taken by WaitFor until FourAlive
// holds as well: one flam-top snapshot may miss a live process that a loaded host has not let it
// discover yet; a process that died fails the wait instead.
void ExpectTheRunsFourProcessesAlive(const Snapshot& s) {
  EXPECT_EQ(s.alive(), 4u) << s.Dump();
  for (const auto& [role, id] : {std::pair<std::string, uint32_t>{"learner", 0},
                                 {"reward", 0},
                                 {"actor", 0},
                                 {"actor", 1}}) {
    EXPECT_TRUE(s.Alive(role, id)) << role << " " << id << " missing:\n" << s.Dump();
  }
}

// The largest episode id of `actor` in the learner's log.csv (0 when it has none).
uint64_t NewestEpisodeOf(const SystemRun& run, uint32_t actor) {
  const auto path = run.run_dir() / "learner" / "log.csv";
  const common::CsvTable table = common::ReadCsv(path);
  const int actor_col = table.Column("actor"), episode_col = table.Column("episode");
  uint64_t newest = 0;
  for (const auto& row : table.rows) {
    if (static_cast<uint32_t>(row[actor_col]) == actor) {
      newest = std::max(newest, static_cast<uint64_t>(row[episode_col]));
    }
  }
  return newest;
}

// Env steps of `actor`'s training episodes in the learner's log.csv.
double LoggedSteps(const SystemRun& run, uint32_t actor) {
  const common::CsvTable table = common::ReadCsv(run.run_dir() / "learner" / "log.csv");
  const int actor_col = table.Column("actor"), length_col = table.Column("length"),
            eval_col = table.Column("eval");
  double steps = 0;
  for (const auto& row : table.rows) {
    if (static_cast<uint32_t>(row[actor_col]) == actor && row[eval_col] == 0) {
      steps += row[length_col];
    }
  }
  return steps;
}

TEST(EndToEndTest, RunLearnsRejectsBadInputAndSurvivesAKilledActor) {
  SystemRun run("e2e", kDomain, TinyRunYaml());
  const CommandResult up = run.Flam("up", {"--actors", "2"});
  ASSERT_EQ(up.exit_code, 0) << up.output;
  std::string last;

  // 1. End to end.
  const auto first = run.WaitFor(
      4, [](const Snapshot& s) { return Trained(s, 2); }, kWait, &last);
  ASSERT_TRUE(first.has_value()) << "the run never got past its seed burst:\n" << last;
  // Version 1 is the learner's seed-phase announcement; actors past it act with learned weights.
  const int64_t v0 = first->WeightsVersion("actor", 0), v1 = first->WeightsVersion("actor", 1);
  const auto rising = run.WaitFor(
      4,
      [&](const Snapshot& s) {
        return s.WeightsVersion("actor", 0) > v0 && s.WeightsVersion("actor", 1) > v1 &&
               FourAlive(s);
      },
      kWait, &last);
  ASSERT_TRUE(rising.has_value()) << "the actors' weights versions did not rise:\n" << last;
  ExpectTheRunsFourProcessesAlive(*rising);
  EXPECT_GT(rising->Metric("reward", 0, "segments_labelled"), 0) << rising->Dump();
  EXPECT_EQ(rising->json()["totals"]["rejected"], 0) << "nothing bad was sent yet";

  // 2. Bad input from a foreign process.
  for (const auto& [kind, readers] : {std::pair<std::string, int>{"garbage-segments", 1},
                                      {"unknown-task-segment", 1},
                                      {"wrong-shape-weights", 2},
                                      {"hostile-segments", 1},
                                      {"hostile-labelled", 1},
                                      {"foreign-weights", 2},
                                      {"far-future-weights", 2},
                                      {"unadmitted-segments", 1},
                                      {"unadmitted-labelled", 1}}) {
    const CommandResult r =
        run.RunTool((BinDir().parent_path() / "tests" / "foreign_publisher").string(),
                    {"--run", run.name(), "--domain", std::to_string(kDomain), "--kind", kind,
                     "--readers", std::to_string(readers)},
                    60s);
    ASSERT_EQ(r.exit_code, 0) << kind << ": " << r.output;
  }
  const int64_t updates_before = static_cast<int64_t>(rising->Metric("learner", 0, "updates"));
  const auto rejected = run.WaitFor(
      4,
      [&](const Snapshot& s) {
        bool all = s.Metric("reward", 0, "rejected.size_mismatch", 0) >= 2 &&
                   s.Metric("reward", 0, "rejected.non_finite", 0) >= 1 &&
                   s.Metric("reward", 0, "rejected.format_version", 0) >= 1 &&
                   s.Metric("reward", 0, "rejected.unknown_task", 0) >= 1 &&
                   s.Metric("reward", 0, "rejected.out_of_range", 0) >= 1 &&
                   s.Metric("learner", 0, "rejected.out_of_range", 0) >= 1 &&
                   s.Metric("learner", 0, "rejected.inconsistent", 0) >= 1 &&
                   s.Metric("reward", 0, "rejected.foreign_writer", 0) >= 8 &&
                   s.Metric("learner", 0, "rejected.foreign_writer", 0) >= 8;
        for (uint32_t actor : {0u, 1u}) {
          all = all && s.Metric("actor", actor, "rejected.wrong_shape", 0) >= 1 &&
                s.Metric("actor", actor, "rejected.foreign_writer", 0) >= 1 &&
                s.Metric("actor", actor, "rejected.out_of_range", 0) >= 1;
        }
        return all;
      },
      kWait, &last);
  ASSERT_TRUE(rejected.has_value()) << "not every bad sample was counted:\n" << last;
  EXPECT_EQ(rejected->Process("reward", 0)->value("rejected", 0.0), 14.0) << rejected->Dump();
  EXPECT_EQ(rejected->Process("learner", 0)->value("rejected", 0.0), 10.0) << rejected->Dump();
  EXPECT_EQ(rejected->json()["totals"]["rejected"], 30.0) << rejected->Dump();
  EXPECT_EQ(rejected->alive(), 4u) << "no hostile sample ended a process:\n" << rejected->Dump();
  EXPECT_EQ(rejected->Metric("learner", 0, "rejected.unknown_task", 0), 0)
      << "the reward service must stop the unknown task's segment";
  // The run goes on: more updates, and the actors took no foreign weights (version 1,000,000 or
  // 4294967295).
  const auto goes_on = run.WaitFor(
      4,
      [&](const Snapshot& s) {
        return s.Metric("learner", 0, "updates") > updates_before + 50 &&
               s.WeightsVersion("actor", 0) > rising->WeightsVersion("actor", 0);
      },
      kWait, &last);
  ASSERT_TRUE(goes_on.has_value()) << "the run stopped after the bad input:\n" << last;
  EXPECT_LT(goes_on->WeightsVersion("actor", 0), 1'000'000);
  EXPECT_LT(goes_on->WeightsVersion("actor", 1), 1'000'000);

  // Status spam: published (to the actors' learner-status readers) and kept for 30 s, while
  // flam-top looks at the run.
  CommandResult spam;
  std::thread spammer([&] {
    spam = run.RunTool((BinDir().parent_path() / "tests" / "foreign_publisher").string(),
                       {"--run", run.name(), "--domain", std::to_string(kDomain), "--kind",
                        "status-spam", "--readers", "2", "--seconds", "30"},
                       90s);
  });
  // expect 0: each snapshot collects for its whole 2 s, so that it holds the whole flood. The
  // invented learner is written last: on a loaded host one snapshot can end before it arrives, so
  // the wait asks for it too (a flam-top that drops it still fails, once the spam has ended).
  const auto spammed = run.WaitFor(
      0,
      [&](const Snapshot& s) {
        return s.json().value("unknown_alive", 0) > 0 &&
               s.json().value("unknown_dropped", 0) > 1000 && FourAlive(s) &&
               s.Process("learner", 9) != nullptr;
      },
      kWait, &last);
  spammer.join();
  ASSERT_EQ(spam.exit_code, 0) << spam.output;
  ASSERT_TRUE(spammed.has_value()) << "flam-top never saw the spam:\n" << last;
  ExpectTheRunsFourProcessesAlive(*spammed);
  const nlohmann::json* fake_learner = spammed->Process("learner", 9);
  ASSERT_NE(fake_learner, nullptr) << spammed->Dump();
  EXPECT_FALSE(fake_learner->value("member", true));

  // A flood from an actor id the run admits (208), straight to the learner, for 10 s. The learner
  // serves its writers in turn (docs/transport.md §7), so the real actors' episodes keep being
  // trained on and the weights keep rising; what the flood gets stays within its fair share
  // (ShareGate: learner.fair_share_factor 3 x the other actors' mean recent steps, plus 1,000
  // steps of slack; its tally decays by at most 10/60 meanwhile). Here the learner's update rate
  // (max_update_lag) is what holds the flood back; tests/learner/service shows the share bound
  // itself, with a learner that takes everything.
  const double steps0 = LoggedSteps(run, 0), steps1 = LoggedSteps(run, 1);
  const CommandResult flood =
      run.RunTool((BinDir().parent_path() / "tests" / "foreign_publisher").string(),
                  {"--run", run.name(), "--domain", std::to_string(kDomain), "--kind",
                   "flood-labelled", "--seconds", "10"},
                  120s);
  ASSERT_EQ(flood.exit_code, 0) << flood.output;
  std::smatch published;
  ASSERT_TRUE(std::regex_search(flood.output, published, std::regex(R"(published (\d+))")))
      << flood.output;
  const double offered_steps = 50.0 * std::stod(published[1]);
  // During the flood (10 s: several episodes of each actor at 50 steps/s).
  EXPECT_GT(LoggedSteps(run, 0), steps0) << "actor 0 was starved by the flood";
  EXPECT_GT(LoggedSteps(run, 1), steps1) << "actor 1 was starved by the flood";
  const auto after_flood = run.WaitFor(
      4,
      [&](const Snapshot& s) {
        return s.WeightsVersion("learner", 0) > spammed->WeightsVersion("learner", 0) &&
               FourAlive(s);
      },
      kWait, &last);
  ASSERT_TRUE(after_flood.has_value()) << "the flood held the run back:\n" << last;
  ExpectTheRunsFourProcessesAlive(*after_flood);
  const double flooder = LoggedSteps(run, 208);
  // The real actors' mean steps so far (+ one episode not logged yet) bound their recent tallies.
  const double others_mean = (LoggedSteps(run, 0) + LoggedSteps(run, 1)) / 2 + 1000;
  EXPECT_LE(flooder, 1.2 * (3 * others_mean + 1000 + 50))
      << "offered " << offered_steps << "; " << after_flood->Dump();
  RecordProperty("flood", "offered " + std::to_string(offered_steps) + " steps, trained on " +
                              std::to_string(flooder) + ", real actors' mean " +
                              std::to_string(others_mean));

  // 3. kill -9 actor 1, then restart it.
  const uint64_t episodes_before_kill = NewestEpisodeOf(run, 1);
  ASSERT_GT(episodes_before_kill, 0u) << "actor 1 finished no episode before the kill";
  ASSERT_TRUE(run.Kill9("actor-1"));
  const auto without_1 = run.WaitFor(
      3,
      [&](const Snapshot& s) {
        return !s.Alive("actor", 1) &&
               s.Metric("learner", 0, "updates") > goes_on->Metric("learner", 0, "updates") + 50;
      },
      kWait, &last);
  ASSERT_TRUE(without_1.has_value()) << "the run did not go on without actor 1:\n" << last;
  const int64_t newest_before_restart = without_1->WeightsVersion("learner", 0);
  const CommandResult scale = run.Flam("scale", {"--actors", "2"});
  ASSERT_EQ(scale.exit_code, 0) << scale.output;
  ASSERT_NE(scale.output.find("started actor-1"), std::string::npos) << scale.output;
  const auto back = run.WaitFor(
      4,
      [&](const Snapshot& s) {
        return s.Alive("actor", 1) && s.Metric("actor", 1, "weights_wait_ms") >= 0 &&
               s.Metric("actor", 1, "segments_sent", 0) > 0;
      },
      kWait, &last);
  ASSERT_TRUE(back.has_value()) << "the restarted actor 1 never got weights:\n" << last;
  // The restarted actor receives the newest weights within 2 s (measured by the actor,
  // from subscribing to the first weights accepted).
  EXPECT_LT(back->Metric("actor", 1, "weights_wait_ms"), 2000) << back->Dump();
  const std::regex first_weights(R"(actor 1: first weights: version (\d+))");
  std::smatch m;
  const std::string log = run.Log("actor-1");
  std::string after_restart = log.substr(log.rfind("actor 1: first weights"));
  ASSERT_TRUE(std::regex_search(after_restart, m, first_weights)) << log;
  EXPECT_GE(std::stoll(m[1]), newest_before_restart)
      << "the restarted actor started from older weights than the learner had published";
  // Its segments are accepted: the learner logs episodes of the new actor-1 process (episode ids
  // grow across restarts, actor.h).
  const auto accepted = run.WaitFor(
      4, [&](const Snapshot&) { return NewestEpisodeOf(run, 1) > episodes_before_kill; }, kWait,
      &last);
  EXPECT_TRUE(accepted.has_value()) << "no episode of the restarted actor reached log.csv";
  EXPECT_EQ(accepted ? accepted->Metric("learner", 0, "rejected.wrong_shape", 0) : -1, 0);

  const CommandResult down = run.Flam("down", {"--timeout", "30"});
  EXPECT_EQ(down.exit_code, 0) << down.output;
  EXPECT_EQ(down.output.find("killed"), std::string::npos) << "a process needed SIGKILL:\n"
                                                           << down.output;
}

}  // namespace
}  // namespace flam::system_test
