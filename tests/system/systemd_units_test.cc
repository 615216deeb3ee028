// The systemd unit templates of deploy/systemd/ run their ExecStart line as systemd would (its
// specifiers and $$ escapes resolved for an instance), with FLAM_BIN pointing at stand-ins that
// record their arguments; the recorded command lines must be what the executables accept (the real
// executable parses them with --print-config), and the learner unit resumes exactly when its run
// directory holds a complete checkpoint.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "tests/learner/service/test_dir.h"
#include "tests/system/system_run.h"

namespace flam::system_test {
namespace {

using namespace std::chrono_literals;
using ::testing::ElementsAre;
namespace fs = std::filesystem;

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The unit's ExecStart with continuation lines joined and, for `instance`, %i, %% and $$ resolved.
std::string ExecStart(const std::string& unit, const std::string& instance) {
  std::istringstream in(ReadFile(SourceDir() / "deploy" / "systemd" / unit));
  std::string line, exec;
  bool in_exec = false;
  while (std::getline(in, line)) {
    if (line.starts_with("ExecStart=")) {
      in_exec = true;
      line = line.substr(std::string("ExecStart=").size());
    } else if (!in_exec) {
      continue;
    }
    const bool more = !line.empty() && line.back() == '\\';
    exec += more ? line.substr(0, line.size() - 1) + " " : line;
    if (!more) break;
  }
  std::string out;
  for (size_t i = 0; i < exec.size(); ++i) {
    if (exec[i] == '%' && i + 1 < exec.size()) {
      out += exec[i + 1] == 'i' ? instance : std::string(1, exec[i + 1]);
      ++i;
    } else if (exec[i] == '$' && i + 1 < exec.size() && exec[i + 1] == '$') {
      out += '$';
      ++i;
    } else {
      out += exec[i];
    }
  }
  return out;
}

class SystemdUnitsTest : public ::testing::Test {
 protected:
  SystemdUnitsTest() : tmp_("flam-systemd") {
    fs::create_directories(bin());
    for (const std::string exe : {"flam-actor", "flam-learner", "flam-reward"}) {
      const fs::path stub = bin() / exe;
      std::ofstream(stub) << "#!/bin/sh\nfor a in \"$@\"; do echo \"$a\"; done > \"$0.args\"\n";
      fs::permissions(stub, fs::perms::owner_all);
    }
  }

  fs::path bin() const { return tmp_.path() / "bin"; }
  fs::path run_dir() const { return tmp_.path() / "var" / "learner"; }

  // Runs the unit's command for `instance`; returns the arguments `exe` was started with.
  std::vector<std::string> Start(const std::string& unit, const std::string& instance,
                                 const std::string& exe) {
    const CommandResult r =
        RunCommand({"/usr/bin/env", "FLAM_BIN=" + bin().string(), "RUN_DIR=" + run_dir().string(),
                    "/bin/sh", "-c", ExecStart(unit, instance)},
                   30s);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    std::vector<std::string> args;
    std::istringstream in(ReadFile(bin() / (exe + ".args")));
    for (std::string a; std::getline(in, a);) args.push_back(a);
    return args;
  }

  // The real executable accepts `args` (with the config file swapped for the main job's).
  void ExpectAccepted(const std::string& exe, std::vector<std::string> args) {
    for (size_t i = 0; i + 1 < args.size(); ++i) {
      if (args[i] == "--config") args[i + 1] = (SourceDir() / "deploy" / "main-job.yaml").string();
    }
    std::vector<std::string> argv = {(BinDir() / exe).string()};
    argv.insert(argv.end(), args.begin(), args.end());
    argv.push_back("--print-config");
    const CommandResult r = RunCommand(argv, 60s);
    EXPECT_EQ(r.exit_code, 0) << exe << " refused the unit's flags:\n" << r.output;
  }

  flam::testing::TestDir tmp_;
};

TEST_F(SystemdUnitsTest, ActorUnitSplitsTheInstanceIntoRunAndActorId) {
  const auto args = Start("flam-actor@.service", "walk1:3", "flam-actor");
  EXPECT_THAT(args,
              ElementsAre("--config", "/etc/flam/walk1.yaml", "--run", "walk1", "--actor-id", "3"));
  ExpectAccepted("flam-actor", args);
}

TEST_F(SystemdUnitsTest, RewardUnitStartsShardZeroOfOne) {
  const auto args = Start("flam-reward@.service", "walk1", "flam-reward");
  EXPECT_THAT(args,
              ElementsAre("--config", "/etc/flam/walk1.yaml", "--run", "walk1", "--shard", "0/1"));
  ExpectAccepted("flam-reward", args);
}

TEST_F(SystemdUnitsTest, LearnerUnitResumesOnlyFromACompleteCheckpoint) {
  const std::vector<std::string> fresh = {"--config",  "/etc/flam/walk1.yaml", "--run", "walk1",
                                          "--run-dir", run_dir().string()};
  EXPECT_EQ(Start("flam-learner@.service", "walk1", "flam-learner"), fresh)
      << "a new run has no checkpoint: start fresh";
  fs::create_directories(run_dir() / "checkpoints" / "checkpoint-000001.tmp");
  EXPECT_EQ(Start("flam-learner@.service", "walk1", "flam-learner"), fresh)
      << "a checkpoint still being written does not count";
  fs::create_directories(run_dir() / "checkpoints" / "checkpoint-000002");
  std::vector<std::string> resume = fresh;
  resume.push_back("--resume");
  const auto args = Start("flam-learner@.service", "walk1", "flam-learner");
  EXPECT_EQ(args, resume) << "a restart resumes from the checkpoint";
  ExpectAccepted("flam-learner", args);
}

}  // namespace
}  // namespace flam::system_test
