// flam-bench-learning: FLAM (lambda per task) against plain TD-MPC2 (lambda 0) with identical
// seeds, model and budget through flam-train-local, one run per task, method and seed in
// OUT/<task>/<method>/seed<S>/ (bench/learning/learning_runs.h), then OUT/summary.json and
// OUT/learning.png (bench/learning/learning_summary.h). --variant NAME:KEY=V[,...] adds a plain
// TD-MPC2 ablation; --reference TASK=LABEL=FILE[#SELECTOR] draws a published curve. Interrupted,
// it stops its runs (they checkpoint), summarises what is finished and exits 0; started again, it
// resumes.
//   flam-bench-learning --config bench/learning/cpu.yaml --tasks h1-stand-v0,h1-walk-v0
//                       --seeds 1,2,3 --out bench-results/learning-cpu --jobs 2
#include <algorithm>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "bench/learning/learning_curves.h"
#include "bench/learning/learning_runs.h"
#include "bench/learning/learning_summary.h"
#include "common/cli.h"
#include "common/config.h"
#include "common/log.h"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  using namespace flam;
  CLI::App app{"FLAM vs plain TD-MPC2 learning curves through flam-train-local (PNG + JSON)"};
  common::ProcessFlags flags;
  common::AddProcessFlags(app, flags, /*with_transport=*/false);
  std::string tasks_text = "h1-stand-v0,h1-walk-v0", seeds_text = "1,2,3",
              out = "bench-results/learning";
  std::string exe, methods_text = "flam,tdmpc2", reach_text;
  int jobs = 2;
  int64_t eval_freq = 2000;
  bool analyze_only = false;
  std::vector<std::string> references, variants;
  app.add_option("--tasks", tasks_text, "comma list of task ids");
  app.add_option("--variant", variants,
                 "NAME:KEY=V[,KEY=V...]: plain TD-MPC2 with these overrides, as one more method "
                 "(repeatable)");
  app.add_option("--reference", references,
                 "TASK=LABEL=FILE[#SELECTOR]: a published curve drawn on TASK's panel "
                 "(repeatable)");
  app.add_option("--seeds", seeds_text, "comma list of run seeds (the same for both methods)");
  app.add_option("--methods", methods_text, "comma list of flam, tdmpc2");
  app.add_option("--out", out, "output directory (runs, summary.json, learning.png)");
  app.add_option("--jobs", jobs, "runs at a time (each is one process)")->check(CLI::Range(1, 256));
  app.add_option("--train-local", exe, "flam-train-local binary (default: beside this one)");
  app.add_option("--reach", reach_text,
                 "comma list of returns for steps-to-reach (default: 10/25/50/100% of the task's "
                 "success bar)");
  app.add_option("--eval-freq", eval_freq,
                 "env steps between evaluations (passed to every run; curves are put on its "
                 "multiples)")
      ->check(CLI::Range(int64_t{1}, int64_t{1} << 40));
  app.add_flag("--analyze-only", analyze_only, "only summarise and plot the finished runs");
  return common::RunProcess("flam-bench-learning", argc, argv, app, flags, [&]() -> int {
    const auto tasks = bench::SplitList(tasks_text);
    std::vector<uint64_t> seeds;
    for (const auto& s : bench::SplitList(seeds_text)) {
      try {
        seeds.push_back(std::stoull(s));
      } catch (const std::exception&) {
        throw common::ConfigError("--seeds: '" + s + "' is not a seed");
      }
    }
    const std::vector<bench::Method> methods = bench::ParseMethods(methods_text, variants);
    if (tasks.empty() || seeds.empty() || methods.empty()) {
      throw common::ConfigError("--tasks, --seeds and --methods must each name at least one");
    }
    if (exe.empty()) exe = (fs::canonical("/proc/self/exe").parent_path() / "flam-train-local");
    if (!analyze_only && !fs::exists(exe)) throw std::runtime_error("no " + exe);
    if (!flags.config_path.empty() && !fs::exists(flags.config_path)) {
      throw common::ConfigError("--config " + flags.config_path + ": no such file");
    }

    bool complete = true;
    if (!analyze_only) {
      std::vector<std::string> sets = flags.overrides;
      sets.push_back("learner.eval_freq=" + std::to_string(eval_freq));
      complete = bench::RunEvery(tasks, seeds, methods, out, jobs, exe, flags.config_path, sets);
    }

    bench::SummarizeAndPlot({tasks, seeds, methods, eval_freq, out, reach_text,
                             bench::ParseReferences(references), complete});
    return 0;
  });
}
