// flam-bench-learning: FLAM (lambda per task, paper Table I) against plain TD-MPC2 (lambda 0) with
// identical seeds, model, budget and everything else, through flam-train-local. For every task,
// seed and method it runs (or, when already finished, reuses) one training run in
// OUT/<task>/<method>/seed<S>/ (train.csv: per episode step, return = R_T, stab_return = R_S,
// train_return = R; eval.csv: evaluation returns), then writes OUT/summary.json and
// OUT/learning.png (mean and min-max band over seeds, the task's success bar dashed; below it the
// mean R_S per step of the training episodes, measured for both methods).
//   flam-bench-learning --config bench/learning/cpu.yaml --tasks h1-stand-v0,h1-walk-v0
//                       --seeds 1,2,3 --out bench-results/learning-cpu --jobs 2
// --variant NAME:KEY=V[,KEY=V...] (repeatable) adds a method: plain TD-MPC2 with those overrides
// (an ablation, e.g. value_0:value_coef=0), run in OUT/<task>/NAME/ and drawn beside the others.
// --reference TASK=LABEL=FILE[#SELECTOR] (repeatable) draws a published curve on TASK's panel
// (learning_curves.h ReadReference: TD-MPC2's results CSV, FLAM's summary CSV, Humanoid-Bench's
// JSON logs), up to the steps the runs reached, and lists it in the summary.
// Interrupted (SIGINT/SIGTERM), it stops its runs (they checkpoint), summarises what is finished
// and exits 0; started again, it skips finished runs and resumes the others.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "actors/sim/registry.h"
#include "bench/learning/learning_curves.h"
#include "common/cli.h"
#include "common/config.h"
#include "common/csv.h"
#include "common/log.h"
#include "common/plot.h"
#include "common/sample_stats.h"
#include "common/shutdown.h"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using flam::bench::Curve;
using nlohmann::json;

struct Method {
  std::string name;
  std::string lambda;             // flam-train-local --lambda
  std::vector<std::string> sets;  // a variant's own overrides (--variant)
};
const std::vector<Method> kMethods = {{"flam", "-1", {}}, {"tdmpc2", "0", {}}};

struct Run {
  std::string task;
  Method method;
  uint64_t seed = 0;
  fs::path dir;
  fs::path done() const { return dir / "done.json"; }
};

std::vector<std::string> SplitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

// Starts one flam-train-local run with its output in run.dir/log.txt.
pid_t Start(const Run& run, const fs::path& exe, const std::string& config,
            const std::vector<std::string>& sets) {
  fs::create_directories(run.dir);
  std::vector<std::string> args = {
      exe.string(), "--task", run.task, "--work-dir", run.dir.string(), "--lambda",
      run.method.lambda, "--set", "seed=" + std::to_string(run.seed),
      // R_S is measured for plain TD-MPC2 too (logged, not trained on).
      "--set", "stab_metrics=true"};
  if (!config.empty()) args.insert(args.end(), {"--config", config});
  for (const auto& s : sets) args.insert(args.end(), {"--set", s});
  for (const auto& s : run.method.sets) args.insert(args.end(), {"--set", s});
  if (fs::exists(run.dir / "checkpoint.pt")) args.emplace_back("--resume");
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  const std::string log = (run.dir / "log.txt").string();
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error("cannot start " + exe.string() + ": " + strerror(rc));
  spdlog::info("started {} {} seed {} (pid {}, log {})", run.task, run.method.name, run.seed, pid,
               log);
  return pid;
}

// Runs every unfinished run, `jobs` at a time. Returns false when interrupted.
bool RunAll(const std::vector<Run>& runs, int jobs, const fs::path& exe, const std::string& config,
            const std::vector<std::string>& sets) {
  using Clock = std::chrono::steady_clock;
  struct Active {
    const Run* run;
    Clock::time_point start;
  };
  std::map<pid_t, Active> active;
  std::set<pid_t> stopped;  // children already sent SIGTERM: once each, they are checkpointing
  size_t next = 0;
  bool failed = false;
  while (true) {
    while (!flam::common::ShutdownRequested() && static_cast<int>(active.size()) < jobs &&
           next < runs.size()) {
      const Run& r = runs[next++];
      if (fs::exists(r.done())) continue;
      active[Start(r, exe, config, sets)] = {&r, Clock::now()};
    }
    if (active.empty()) break;
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid <= 0) {
      if (flam::common::WaitForShutdown(std::chrono::milliseconds(500))) {
        for (const auto& [p, a] : active) {
          if (stopped.insert(p).second) kill(p, SIGTERM);  // they checkpoint and exit 0
        }
        std::this_thread::sleep_for(
            std::chrono::milliseconds(100));  // the wait returns at once now
      }
      continue;
    }
    const auto it = active.find(pid);
    if (it == active.end()) continue;
    const Run& r = *it->second.run;
    const double wall = std::chrono::duration<double>(Clock::now() - it->second.start).count();
    active.erase(it);
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    double before = 0;  // wall time of earlier, interrupted attempts
    if (fs::exists(r.dir / "partial_wall_s")) std::ifstream(r.dir / "partial_wall_s") >> before;
    if (ok && !flam::common::ShutdownRequested()) {
      std::ofstream(r.done()) << json{{"wall_s", before + wall}}.dump() << "\n";
      spdlog::info("finished {} {} seed {} in {:.0f} s", r.task, r.method.name, r.seed,
                   before + wall);
    } else if (ok) {
      std::ofstream(r.dir / "partial_wall_s") << before + wall << "\n";
    } else {
      failed = true;
      spdlog::error("{} {} seed {} failed (status {}); see {}", r.task, r.method.name, r.seed,
                    status, (r.dir / "log.txt").string());
    }
  }
  if (failed) throw std::runtime_error("some runs failed (see the logs named above)");
  return !flam::common::ShutdownRequested();
}

json BandJson(const flam::bench::SeedBand& b, size_t i) {
  return {{"mean", b.mean[i]}, {"std", b.stddev[i]}, {"min", b.min[i]}, {"max", b.max[i]}};
}

json MeanStd(const std::vector<double>& v) {
  const flam::common::MeanSd s = flam::common::SampleMeanSd(v);
  return {{"mean", s.mean}, {"std", s.sd}, {"per_seed", v}};
}

json NumberOrNull(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

}  // namespace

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
    const auto tasks = SplitList(tasks_text);
    std::vector<uint64_t> seeds;
    for (const auto& s : SplitList(seeds_text)) {
      try {
        seeds.push_back(std::stoull(s));
      } catch (const std::exception&) {
        throw common::ConfigError("--seeds: '" + s + "' is not a seed");
      }
    }
    std::vector<Method> methods;
    for (const auto& m : SplitList(methods_text)) {
      const auto it = std::find_if(kMethods.begin(), kMethods.end(),
                                   [&](const Method& k) { return k.name == m; });
      if (it == kMethods.end()) throw common::ConfigError("--methods: unknown method '" + m + "'");
      methods.push_back(*it);
    }
    for (const auto& v : variants) {
      const size_t colon = v.find(':');
      const std::string name = v.substr(0, colon);
      if (colon == std::string::npos || name.empty() || colon + 1 >= v.size() ||
          name.find_first_not_of(
              "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-") !=
              std::string::npos) {
        throw common::ConfigError("--variant '" + v +
                                  "': expected NAME:KEY=V[,KEY=V...] with a plain NAME");
      }
      methods.push_back({name, "0", SplitList(v.substr(colon + 1))});
    }
    if (tasks.empty() || seeds.empty() || methods.empty()) {
      throw common::ConfigError("--tasks, --seeds and --methods must each name at least one");
    }
    struct Reference {
      std::string label;
      bench::ReferenceBand band;
    };
    std::map<std::string, std::vector<Reference>> refs;  // by task
    for (const auto& r : references) {
      const size_t a = r.find('='), b = a == std::string::npos ? a : r.find('=', a + 1);
      if (b == std::string::npos) {
        throw common::ConfigError("--reference '" + r + "': expected TASK=LABEL=FILE[#SELECTOR]");
      }
      const std::string file = r.substr(b + 1);
      const size_t hash = file.find('#');
      refs[r.substr(0, a)].push_back(
          {r.substr(a + 1, b - a - 1),
           bench::ReadReference(file.substr(0, hash),
                                hash == std::string::npos ? "" : file.substr(hash + 1))});
    }
    std::map<std::string, double> success_bar;
    for (const auto& t : tasks) success_bar[t] = sim::MakeEnv(t, {})->spec().success_bar;
    if (exe.empty()) exe = (fs::canonical("/proc/self/exe").parent_path() / "flam-train-local");
    if (!analyze_only && !fs::exists(exe)) throw std::runtime_error("no " + exe);
    if (!flags.config_path.empty() && !fs::exists(flags.config_path)) {
      throw common::ConfigError("--config " + flags.config_path + ": no such file");
    }

    std::vector<Run> runs;
    for (const auto& t : tasks)
      for (const uint64_t s : seeds)
        for (const auto& m : methods)
          runs.push_back({t, m, s, fs::path(out) / t / m.name / ("seed" + std::to_string(s))});
    bool complete = true;
    if (!analyze_only) {
      // The config file is copied so the summary names exactly what ran.
      fs::create_directories(out);
      if (!flags.config_path.empty()) {
        fs::copy_file(flags.config_path, fs::path(out) / "config.yaml",
                      fs::copy_options::overwrite_existing);
      }
      const auto started = std::chrono::steady_clock::now();
      std::vector<std::string> sets = flags.overrides;
      sets.push_back("eval_freq=" + std::to_string(eval_freq));
      complete = RunAll(runs, jobs, exe, flags.config_path, sets);
      spdlog::info(
          "runs {} after {:.0f} s", complete ? "finished" : "interrupted",
          std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
    }

    // Summary and plot over the finished runs.
    json summary = {{"tasks", json::object()},
                    {"seeds", seeds},
                    {"eval_freq", eval_freq},
                    {"complete", complete}};
    summary["machine"] = {{"cores", std::thread::hardware_concurrency()}};
    common::Figure fig(2, static_cast<int>(tasks.size()));
    fig.set_title(
        "Evaluation return (mean, min-max over seeds); below, R_S per step of the training "
        "episodes "
        "(robot tasks)");
    for (size_t ti = 0; ti < tasks.size(); ++ti) {
      const std::string& task = tasks[ti];
      json tj = {{"success_bar", success_bar[task]}, {"methods", json::object()}};
      std::vector<double> reach;
      for (const auto& r : SplitList(reach_text)) reach.push_back(std::stod(r));
      if (reach.empty()) {
        for (double f : {0.1, 0.25, 0.5, 1.0}) reach.push_back(f * success_bar[task]);
      }
      common::Panel& top = fig.panel(0, static_cast<int>(ti));
      top.title = task;
      top.x_label = "env steps";
      top.y_label = "episode return";
      common::Panel& bottom = fig.panel(1, static_cast<int>(ti));
      bottom.x_label = "env steps";
      bottom.y_label = "R_S per step (training episodes)";
      bottom.x_range.min = 0;
      for (const auto& m : methods) {
        std::vector<Curve> curves;
        std::vector<double> walls, finals, areas;
        std::vector<common::CsvTable> trains;  // each run's train.csv, read once
        for (const uint64_t s : seeds) {
          const Run r{task, m, s, fs::path(out) / task / m.name / ("seed" + std::to_string(s))};
          if (!fs::exists(r.done())) continue;
          curves.push_back(bench::SnapToGrid(bench::ReadEvalCurve(r.dir / "eval.csv"),
                                             static_cast<double>(eval_freq)));
          if (curves.back().step.empty()) {
            curves.pop_back();
            continue;
          }
          trains.push_back(common::ReadCsv(r.dir / "train.csv"));
          walls.push_back(json::parse(std::ifstream(r.done())).at("wall_s").get<double>());
          finals.push_back(curves.back().value.back());
          areas.push_back(bench::NormalisedArea(curves.back()));
        }
        if (curves.empty()) continue;
        const bench::SeedBand band = bench::Aggregate(curves);
        json mj = {{"seeds_finished", band.seeds},
                   {"final_return", MeanStd(finals)},
                   {"area_under_curve_mean_return", MeanStd(areas)},
                   {"wall_s", MeanStd(walls)}};
        json at = json::object();
        for (size_t i = 0; i < band.step.size(); ++i) {
          at[std::to_string(static_cast<int64_t>(band.step[i]))] = BandJson(band, i);
        }
        mj["return_at_step"] = at;
        json to_reach = json::object();
        for (double thr : reach) {
          json per_seed = json::array();
          for (const Curve& c : curves) {
            const auto s = bench::StepsToReach(c, thr);
            per_seed.push_back(s ? json(*s) : json(nullptr));
          }
          to_reach[fmt::format("{:g}", thr)] = per_seed;
        }
        mj["steps_to_reach"] = to_reach;
        // R_S and R_T per step of the training episodes, per evaluation interval, mean over seeds.
        std::vector<double> rs_x, rs_y;
        double last_from = 0, last_to = 0;
        for (size_t i = 0; i + 1 < band.step.size(); ++i) {
          double sum = 0;
          int n = 0;
          for (const auto& train : trains) {
            const double v =
                bench::PerStepMean(train, "stab_return", band.step[i], band.step[i + 1]);
            if (std::isfinite(v)) sum += v, ++n;
          }
          rs_x.push_back(band.step[i + 1]);
          rs_y.push_back(n > 0 ? sum / n : NAN);
          last_from = band.step[i], last_to = band.step[i + 1];
        }
        std::vector<double> rs_last, rt_last;
        for (const auto& train : trains) {
          rs_last.push_back(bench::PerStepMean(train, "stab_return", last_from, last_to));
          rt_last.push_back(bench::PerStepMean(train, "return", last_from, last_to));
        }
        mj["last_interval"] = {{"from_step", last_from},
                               {"to_step", last_to},
                               {"r_s_per_step", MeanStd(rs_last)},
                               {"r_t_per_step", MeanStd(rt_last)}};
        tj["methods"][m.name] = mj;
        const std::string label =
            m.name == "flam" ? "FLAM" : (m.name == "tdmpc2" ? "TD-MPC2" : "TD-MPC2, " + m.name);
        top.series.push_back({.label = label, .x = band.step, .y = band.mean});
        top.bands.push_back({.label = label, .x = band.step, .lo = band.min, .hi = band.max});
        bottom.series.push_back({.label = label, .x = rs_x, .y = rs_y});
      }
      bool any_rs = false;
      for (const auto& sr : bottom.series) {
        for (double y : sr.y) any_rs |= std::isfinite(y);
      }
      if (!any_rs) bottom.title = "no R_S: " + task + " is not a robot task";
      double max_step = 0;
      for (const auto& sr : top.series) {
        for (double x : sr.x) max_step = std::max(max_step, x);
      }
      for (const auto& ref : refs[task]) {
        const bench::ReferenceBand b = ref.band.Until(max_step);
        top.series.push_back({.label = ref.label, .x = b.step, .y = b.mean});
        top.bands.push_back({.label = ref.label, .x = b.step, .lo = b.min, .hi = b.max});
        tj["references"][ref.label] = {
            {"seeds", b.seeds}, {"step", b.step}, {"mean", b.mean}, {"min", b.min}, {"max", b.max}};
      }
      if (tj["methods"].contains("flam") && tj["methods"].contains("tdmpc2")) {
        const auto& f = tj["methods"]["flam"];
        const auto& p = tj["methods"]["tdmpc2"];
        tj["flam_minus_tdmpc2"] = {
            {"final_return", NumberOrNull(f["final_return"]["mean"].get<double>() -
                                          p["final_return"]["mean"].get<double>())},
            {"area_under_curve",
             NumberOrNull(f["area_under_curve_mean_return"]["mean"].get<double>() -
                          p["area_under_curve_mean_return"]["mean"].get<double>())}};
      }
      // The success bar dashed, as in the paper's figures, unless it is so far above the curves
      // that drawing it would flatten them; then the title names it.
      double data_max = 0;
      for (const auto& b : top.bands) {
        for (double y : b.hi) data_max = std::max(data_max, y);
      }
      if (success_bar[task] <= 0) {
        // No success bar (the DMC anchor): nothing to draw.
      } else if (success_bar[task] <= 3 * data_max) {
        top.ref_lines.push_back({.label = "success", .y = success_bar[task]});
      } else {
        top.title = fmt::format("{} (success bar {:g}, off the scale)", task, success_bar[task]);
      }
      summary["tasks"][task] = tj;
    }
    fs::create_directories(out);
    std::ofstream(fs::path(out) / "summary.json") << summary.dump(2) << "\n";
    common::SavePng(fig, fs::path(out) / "learning.png", 640 * static_cast<int>(tasks.size()), 900);
    std::cout << summary.dump(2) << std::endl;
    spdlog::info("wrote {}/summary.json and {}/learning.png", out, out);
    return 0;
  });
}
