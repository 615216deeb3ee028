#include "bench/learning/learning_curves.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>

namespace flam::bench {
namespace {

namespace fs = std::filesystem;

fs::path TempFile(const std::string& name, const std::string& text) {
  fs::path p = fs::temp_directory_path() / (std::to_string(getpid()) + "_" + name);
  std::ofstream(p) << text;
  return p;
}

TEST(LearningCurves, EvalCurveKeepsTheLastEvaluationOfAStepLoggedTwiceByAResume) {
  const auto p = TempFile("eval.csv",
                          "step,episode,mean_return,mean_length,episodes,elapsed_s\n"
                          "0,0,1,1000,3,0\n1000,1,5,1000,3,1\n2000,2,7,1000,3,2\n"
                          "2000,2,8,1000,3,3\n3000,3,9,1000,3,4\n");
  const Curve c = ReadEvalCurve(p);
  EXPECT_EQ(c.step, (std::vector<double>{0, 1000, 2000, 3000}));
  EXPECT_EQ(c.value, (std::vector<double>{1, 5, 8, 9}));
}

TEST(LearningCurves, MissingFilesAndColumnsAreNamed) {
  EXPECT_THROW(ReadEvalCurve("/nonexistent/eval.csv"), std::runtime_error);
  const auto p = TempFile("bad_eval.csv", "step,return\n0,1\n");
  try {
    ReadEvalCurve(p);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("mean_return"), std::string::npos) << e.what();
  }
}

TEST(LearningCurves, AggregateUsesTheStepsEverySeedReachedWithSampleSpread) {
  const Curve a{{0, 1000, 2000}, {0, 10, 20}};
  const Curve b{{0, 1000}, {2, 14}};
  const SeedBand band = Aggregate({a, b});
  EXPECT_EQ(band.seeds, 2);
  ASSERT_EQ(band.step, (std::vector<double>{0, 1000}));
  EXPECT_DOUBLE_EQ(band.mean[1], 12);
  EXPECT_DOUBLE_EQ(band.min[1], 10);
  EXPECT_DOUBLE_EQ(band.max[1], 14);
  EXPECT_NEAR(band.stddev[1], std::sqrt(8.0), 1e-12);  // (10-12)^2 + (14-12)^2 over n-1 = 1
  EXPECT_THROW(Aggregate({}), std::invalid_argument);
}

TEST(LearningCurves, EvaluationsSnapToTheMultipleOfTheEvalFrequencyTheyBelongTo) {
  // Evaluations at the first episode end after 0, 2000, 4000 (the last one twice, resumed).
  const Curve c{{0, 2233, 4100, 4100}, {1, 2, 3, 4}};
  const Curve snapped = SnapToGrid(c, 2000);
  EXPECT_EQ(snapped.step, (std::vector<double>{0, 2000, 4000}));
  EXPECT_EQ(snapped.value, (std::vector<double>{1, 2, 4}));
  EXPECT_EQ(SnapToGrid(c, 0).step, c.step);
}

TEST(LearningCurves, AreaIsTheTrapezoidMeanAndReachIsTheFirstEvaluatedStep) {
  const Curve c{{0, 1000, 3000}, {0, 100, 100}};
  // (0.5*(0+100)*1000 + 100*2000) / 3000 = 250000 / 3000.
  EXPECT_NEAR(NormalisedArea(c), 250000.0 / 3000.0, 1e-9);
  EXPECT_DOUBLE_EQ(ValueAt(c, 500), 50);
  EXPECT_DOUBLE_EQ(ValueAt(c, 5000), 100);
  EXPECT_EQ(StepsToReach(c, 100), 1000);
  EXPECT_EQ(StepsToReach(c, 101), std::nullopt);
  EXPECT_TRUE(std::isnan(NormalisedArea(Curve{})));
}

TEST(LearningCurves, PerStepMeanDividesByTheEpisodeLengthsInTheInterval) {
  const auto p = TempFile("train.csv",
                          "step,episode,return,length,stab_return\n"
                          "100,0,10,100,50\n300,1,40,200,\n600,2,90,300,150\n");
  // (300, 600]: the third episode only.
  EXPECT_DOUBLE_EQ(PerStepMean(p, "stab_return", 300, 600), 0.5);
  // (0, 600]: episodes 0 and 2 have R_S; the empty cell is not a zero.
  EXPECT_DOUBLE_EQ(PerStepMean(p, "stab_return", 0, 600), 200.0 / 400.0);
  EXPECT_DOUBLE_EQ(PerStepMean(p, "return", 0, 600), 140.0 / 600.0);
  EXPECT_TRUE(std::isnan(PerStepMean(p, "stab_return", 1000, 2000)));
}

TEST(LearningCurves, MeanPerEpisodeCountsTheEpisodesThatEndedInTheInterval) {
  const auto p = TempFile("train_episodes.csv",
                          "step,episode,return,length,stab_return\n"
                          "100,0,10,100,50\n300,1,40,200,\n600,2,90,300,150\n");
  const common::CsvTable t = common::ReadCsv(p);
  // (0, 600]: the three episodes, whatever their lengths.
  const EpisodeMean all = MeanPerEpisode(t, "return", 0, 600);
  EXPECT_DOUBLE_EQ(all.mean, 140.0 / 3);
  EXPECT_EQ(all.episodes, 3);
  // The interval is open on the left: the episode ending at 100 is not in (100, 600].
  EXPECT_EQ(MeanPerEpisode(t, "return", 100, 600).episodes, 2);
  // An empty cell is no episode; none at all is NaN.
  const EpisodeMean rs = MeanPerEpisode(t, "stab_return", 0, 600);
  EXPECT_DOUBLE_EQ(rs.mean, 100);
  EXPECT_EQ(rs.episodes, 2);
  EXPECT_TRUE(std::isnan(MeanPerEpisode(t, "return", 600, 1000).mean));
  EXPECT_THROW(MeanPerEpisode(t, "no_such_column", 0, 600), std::runtime_error);
}

TEST(LearningCurves, PublishedCurvesReadInEachFormat) {
  // TD-MPC2's results CSV: one curve per seed.
  const auto tdmpc2 = ReadReference(
      TempFile("tdmpc2.csv", "step,reward,seed\n0,2,1\n100000,800,1\n0,4,2\n100000,860,2\n"), "");
  ASSERT_EQ(tdmpc2.step, (std::vector<double>{0, 100000}));
  EXPECT_EQ(tdmpc2.seeds, 2);
  EXPECT_DOUBLE_EQ(tdmpc2.mean[1], 830);
  EXPECT_DOUBLE_EQ(tdmpc2.min[1], 800);
  // A summary CSV, by task/method.
  const auto flam = ReadReference(TempFile("flam.csv",
                                           "task,method,step,mean,min,max,n_seeds\n"
                                           "Walk,FLAM,100000,11,6.6,19.5,3\n"
                                           "Walk,FLAM,250000,78,13,122,3\n"
                                           "Stand,FLAM,100000,63,47,92,3\n"),
                                  "Walk/FLAM");
  ASSERT_EQ(flam.step.size(), 2u);
  EXPECT_DOUBLE_EQ(flam.max[1], 122);
  EXPECT_EQ(flam.seeds, 3);
  // Humanoid-Bench's JSON logs, in millions of steps.
  const auto hb = ReadReference(
      TempFile("hb.json",
               R"({"walk": {"TD-MPC2": {"seed_0": {"million_steps": [0, 0.01], "return": [4, 6]},)"
               R"( "seed_1": {"million_steps": [0, 0.01], "return": [2, 8]}}}})"),
      "walk/TD-MPC2");
  ASSERT_EQ(hb.step, (std::vector<double>{0, 10000}));
  EXPECT_DOUBLE_EQ(hb.mean[1], 7);
  // The part within the runs' steps keeps the first point beyond them.
  EXPECT_EQ(flam.Until(120000).step.size(), 2u);
  EXPECT_EQ(flam.Until(90000).step.size(), 1u);
  // Errors name the file and the selector.
  try {
    ReadReference(TempFile("flam2.csv", "task,method,step,mean,min,max\n"), "Run/FLAM");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("Run/FLAM"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ReadReference(TempFile("bad.csv", "a,b\n1,2\n"), ""), std::runtime_error);
}

}  // namespace
}  // namespace flam::bench
