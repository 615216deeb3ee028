#include "bench/learning/learning_summary.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace flam::bench {
namespace {

namespace fs = std::filesystem;

void Write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

// Seed 1 finished (done.json), seed 2 stopped at 2000 steps: the summary counts seed 1 only,
// lists seed 2 (and seed 3, whose log is unreadable) as unfinished and says the set is not
// complete.
TEST(LearningSummary, AStoppedRunIsListedApartAndTheTrainingReturnIsPerInterval) {
  const fs::path out = fs::temp_directory_path() / ("summary_" + std::to_string(getpid()));
  fs::remove_all(out);
  const fs::path runs = out / "dmc-cartpole-swingup-v0" / "tdmpc2";
  const std::string eval_header = "step,episode,mean_return,mean_length,episodes,elapsed_s\n";
  Write(runs / "seed1" / "eval.csv",
        eval_header + "0,0,30,1000,3,0\n1000,1,200,1000,3,1\n2000,2,400,1000,3,2\n");
  Write(runs / "seed1" / "train.csv",
        "step,episode,return,length,stab_return\n"
        "500,0,10,500,\n1000,1,30,500,\n1500,2,100,500,\n2000,3,300,500,\n");
  Write(runs / "seed1" / "done.json", R"({"wall_s": 12.5})");
  Write(runs / "seed2" / "eval.csv", eval_header + "0,0,25,1000,3,0\n1000,1,150,1000,3,1\n");
  Write(runs / "seed2" / "train.csv", "step,episode,return,length,stab_return\n1700,3,90,500,\n");
  // Seed 3's log is broken: named in the summary, the others still summarised.
  Write(runs / "seed3" / "eval.csv", "episode,mean_length\n0,1000\n");

  const nlohmann::json s = SummarizeAndPlot({.tasks = {"dmc-cartpole-swingup-v0"},
                                             .seeds = {1, 2, 3},
                                             .methods = ParseMethods("tdmpc2", {}),
                                             .eval_freq = 1000,
                                             .out = out.string(),
                                             .reach_text = "",
                                             .references = {}});
  EXPECT_FALSE(s["complete"].get<bool>());
  const auto& task = s["tasks"]["dmc-cartpole-swingup-v0"];
  const auto& m = task["methods"]["tdmpc2"];
  EXPECT_EQ(m["seeds_finished"].get<int>(), 1);
  EXPECT_DOUBLE_EQ(m["final_return"]["mean"].get<double>(), 400);
  // Episodes ending in (0, 1000] and (1000, 2000]: (10 + 30) / 2 and (100 + 300) / 2.
  const auto& per = m["training_task_return_per_episode"];
  ASSERT_EQ(per.size(), 2u);
  EXPECT_DOUBLE_EQ(per[0]["mean"].get<double>(), 20);
  EXPECT_DOUBLE_EQ(per[1]["mean"].get<double>(), 200);
  EXPECT_DOUBLE_EQ(per[1]["to_step"].get<double>(), 2000);
  EXPECT_EQ(per[1]["episodes_per_seed"][0].get<int>(), 2);
  const auto& unfinished = task["unfinished_runs"]["tdmpc2"];
  ASSERT_EQ(unfinished.size(), 2u);
  EXPECT_EQ(unfinished[1]["seed"].get<int>(), 3);
  EXPECT_NE(unfinished[1]["error"].get<std::string>().find("seed3/eval.csv: no column"),
            std::string::npos);
  EXPECT_EQ(unfinished[0]["seed"].get<int>(), 2);
  EXPECT_DOUBLE_EQ(unfinished[0]["last_eval_step"].get<double>(), 1000);
  EXPECT_DOUBLE_EQ(unfinished[0]["last_eval_return"].get<double>(), 150);
  EXPECT_DOUBLE_EQ(unfinished[0]["trained_to_step"].get<double>(), 1700);
  EXPECT_TRUE(fs::exists(out / "summary.json"));
  fs::remove_all(out);
}

}  // namespace
}  // namespace flam::bench
