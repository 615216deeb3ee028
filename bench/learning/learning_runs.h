// flam-bench-learning's runs: one flam-train-local process per task, method and seed, `jobs` at a
// time, each in OUT/<task>/<method>/seed<S>/ with its log; a finished run leaves done.json (its
// wall time) and is skipped when started again, an interrupted one resumes from its checkpoint.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace flam::bench {

struct Method {
  std::string name;
  std::string lambda;             // flam-train-local --lambda
  std::vector<std::string> sets;  // a variant's own overrides (--variant)
};
// FLAM (the task's lambda) and plain TD-MPC2 (lambda 0).
extern const std::vector<Method> kMethods;

struct Run {
  std::string task;
  Method method;
  uint64_t seed = 0;
  std::filesystem::path dir;
  std::filesystem::path done() const { return dir / "done.json"; }
};

// "a,b,,c" -> {"a", "b", "c"}.
std::vector<std::string> SplitList(const std::string& s);

// The methods named in `methods_text` ("flam,tdmpc2") followed by one plain TD-MPC2 method per
// `variants` entry (NAME:KEY=V[,KEY=V...]). Throws common::ConfigError naming a bad entry.
std::vector<Method> ParseMethods(const std::string& methods_text,
                                 const std::vector<std::string>& variants);

// Runs every unfinished run with `exe` (flam-train-local), `config` and the `sets` overrides,
// `jobs` at a time. On shutdown (SIGINT/SIGTERM) each running child gets one SIGTERM and
// checkpoints. Returns false when interrupted; throws std::runtime_error when a run failed.
bool RunAll(const std::vector<Run>& runs, int jobs, const std::filesystem::path& exe,
            const std::string& config, const std::vector<std::string>& sets);

// Every task x seed x method in OUT/<task>/<method>/seed<S>/, through RunAll; copies `config` to
// OUT/config.yaml first, so that the results name exactly what ran. Returns false when interrupted.
bool RunEvery(const std::vector<std::string>& tasks, const std::vector<uint64_t>& seeds,
              const std::vector<Method>& methods, const std::filesystem::path& out, int jobs,
              const std::filesystem::path& exe, const std::string& config,
              const std::vector<std::string>& sets);

}  // namespace flam::bench
