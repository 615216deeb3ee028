#include "common/config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace flam::common {
namespace {

using ::testing::HasSubstr;

struct PlannerSection {
  int horizon = 3;
  std::string mode = "mppi";
  std::vector<int> dims = {256, 512};
  template <class V>
  void Visit(V& v) {
    v.Field("horizon", horizon, "planning horizon", Range<int>{1, 64});
    v.Choice("mode", mode, "how actions are chosen", {"mppi", "policy"});
    v.Field("dims", dims, "hidden sizes");
  }
};

struct TestConfig {
  double lr = 3e-4;
  uint32_t seed = 1;
  bool eval = false;
  std::string name = "run";
  PlannerSection planner;
  template <class V>
  void Visit(V& v) {
    v.Field("lr", lr, "learning rate", Range<double>{0.0, 1.0});
    v.Field("seed", seed, "run seed");
    v.Field("eval", eval, "evaluate only");
    v.Field("name", name, "run name");
    v.Section("planner", planner);
  }
};

TEST(ConfigTest, DefaultsSurviveAnEmptyDocument) {
  TestConfig cfg;
  LoadConfigFromString(cfg, "");
  EXPECT_EQ(cfg.planner.horizon, 3);
  EXPECT_DOUBLE_EQ(cfg.lr, 3e-4);
}

TEST(ConfigTest, YamlValuesAndOverridesApplyInOrder) {
  TestConfig cfg;
  LoadConfigFromString(cfg, "lr: 0.001\nplanner:\n  horizon: 5\n  dims: [64, 64, 32]\n",
                       {"planner.horizon=7", "eval=true", "planner.dims=8,16"});
  EXPECT_DOUBLE_EQ(cfg.lr, 0.001);
  EXPECT_EQ(cfg.planner.horizon, 7);
  EXPECT_TRUE(cfg.eval);
  EXPECT_EQ(cfg.planner.dims, (std::vector<int>{8, 16}));
}

// Found by tests/fuzz/run_file_fuzzer: a YAML complex key ("? ...") ended the process with
// yaml-cpp's bad_conversion instead of a ConfigError.
TEST(ConfigTest, AKeyThatIsNotAPlainNameIsAConfigError) {
  TestConfig cfg;
  for (const char* text : {"?\n:", "? [a, b]\n: 3\n", "planner:\n  ? {x: 1}\n  : 2\n"}) {
    try {
      LoadConfigFromString(cfg, text);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const ConfigError& e) {
      EXPECT_THAT(e.what(), HasSubstr("not a plain name")) << text;
    }
  }
}

TEST(ConfigTest, UnknownKeyIsAnErrorNamingTheKey) {
  TestConfig cfg;
  try {
    LoadConfigFromString(cfg, "planner:\n  horizn: 5\n");
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("planner.horizn"));
    EXPECT_THAT(e.what(), HasSubstr("horizon"));
  }
}

TEST(ConfigTest, OutOfRangeValueNamesKeyValueAndRange) {
  TestConfig cfg;
  try {
    LoadConfigFromString(cfg, "planner:\n  horizon: 100\n");
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("planner.horizon"));
    EXPECT_THAT(e.what(), HasSubstr("100"));
    EXPECT_THAT(e.what(), HasSubstr("[1, 64]"));
  }
}

TEST(ConfigTest, BadChoiceListsAllowedValues) {
  TestConfig cfg;
  try {
    LoadConfigFromString(cfg, "", {"planner.mode=greedy"});
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("greedy"));
    EXPECT_THAT(e.what(), HasSubstr("mppi, policy"));
  }
}

TEST(ConfigTest, MalformedScalarsAreRejected) {
  TestConfig cfg;
  EXPECT_THROW(LoadConfigFromString(cfg, "seed: -1\n"), ConfigError);
  EXPECT_THROW(LoadConfigFromString(cfg, "seed: 5000000000\n"), ConfigError);
  EXPECT_THROW(LoadConfigFromString(cfg, "lr: fast\n"), ConfigError);
  EXPECT_THROW(LoadConfigFromString(cfg, "lr: nan\n"), ConfigError);
  EXPECT_THROW(LoadConfigFromString(cfg, "eval: maybe\n"), ConfigError);
  EXPECT_THROW(LoadConfigFromString(cfg, "planner: 3\n"), ConfigError);
  EXPECT_THROW(LoadConfigFromString(cfg, "lr: [1, 2\n"), ConfigError);
  EXPECT_THROW(LoadConfigFromString(cfg, "", {"nosuchkey=1"}), ConfigError);
  EXPECT_THROW(LoadConfigFromString(cfg, "", {"novalue"}), ConfigError);
}

TEST(ConfigTest, DumpRoundTrips) {
  TestConfig cfg;
  LoadConfigFromString(cfg, "", {"name=my run", "planner.horizon=9", "lr=0.125"});
  TestConfig again;
  LoadConfigFromString(again, DumpConfig(cfg));
  EXPECT_EQ(again.name, "my run");
  EXPECT_EQ(again.planner.horizon, 9);
  EXPECT_DOUBLE_EQ(again.lr, 0.125);
  EXPECT_EQ(again.planner.dims, cfg.planner.dims);
}

TEST(ConfigTest, MissingFileIsAClearError) {
  TestConfig cfg;
  try {
    LoadConfig(cfg, "/nonexistent/flam.yaml", {});
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/flam.yaml"));
  }
}

}  // namespace
}  // namespace flam::common
