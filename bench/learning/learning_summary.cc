#include "bench/learning/learning_summary.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include "common/config.h"
#include "common/csv.h"
#include "common/log.h"
#include "common/plot.h"
#include "common/statistics.h"
#include "tasks/catalogue.h"

namespace flam::bench {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json BandJson(const SeedBand& b, size_t i) {
  return {{"mean", b.mean[i]}, {"std", b.stddev[i]}, {"min", b.min[i]}, {"max", b.max[i]}};
}

json MeanStd(const std::vector<double>& v) {
  const common::MeanSd s = common::SampleMeanSd(v);
  return {{"mean", s.mean}, {"std", s.sd}, {"per_seed", v}};
}

json NumberOrNull(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

// A run started but without done.json (stopped, or still running): its seed, last evaluation and
// the last step it trained to; null when it has not evaluated yet. Unreadable logs are named in
// "error" rather than stopping the summary of the finished runs.
json PartialRun(const Run& r) {
  if (!fs::exists(r.dir / "eval.csv")) return nullptr;
  Curve c;
  try {
    c = ReadEvalCurve(r.dir / "eval.csv");
  } catch (const std::exception& e) {
    return {{"seed", r.seed}, {"error", e.what()}};
  }
  if (c.step.empty()) return nullptr;
  json p = {
      {"seed", r.seed}, {"last_eval_step", c.step.back()}, {"last_eval_return", c.value.back()}};
  if (fs::exists(r.dir / "train.csv")) {
    common::CsvTable t;
    try {
      t = common::ReadCsv(r.dir / "train.csv");
    } catch (const std::exception& e) {
      p["error"] = e.what();
    }
    if (const int step = t.Column("step"); step >= 0 && !t.rows.empty()) {
      p["trained_to_step"] = t.rows.back()[step];
    }
  }
  return p;
}

}  // namespace

std::map<std::string, std::vector<SummaryOptions::Reference>> ParseReferences(
    const std::vector<std::string>& references) {
  std::map<std::string, std::vector<SummaryOptions::Reference>> refs;  // by task
  for (const auto& r : references) {
    const size_t a = r.find('='), b = a == std::string::npos ? a : r.find('=', a + 1);
    if (b == std::string::npos) {
      throw common::ConfigError("--reference '" + r + "': expected TASK=LABEL=FILE[#SELECTOR]");
    }
    const std::string file = r.substr(b + 1);
    const size_t hash = file.find('#');
    refs[r.substr(0, a)].push_back(
        {r.substr(a + 1, b - a - 1),
         ReadReference(file.substr(0, hash),
                       hash == std::string::npos ? "" : file.substr(hash + 1))});
  }
  return refs;
}

json SummarizeAndPlot(const SummaryOptions& o) {
  const auto& tasks = o.tasks;
  const auto& seeds = o.seeds;
  const auto& methods = o.methods;
  const int64_t eval_freq = o.eval_freq;
  const std::string& out = o.out;
  const bool complete = o.complete;
  std::map<std::string, double> success_bar;
  for (const auto& t : tasks) success_bar[t] = flam::tasks::FindTask(t).def->success_bar;
  // Summary and plot over the finished runs.
  json summary = {{"tasks", json::object()},
                  {"seeds", seeds},
                  {"eval_freq", eval_freq},
                  {"complete", complete}};
  summary["machine"] = {{"cores", std::thread::hardware_concurrency()}};
  common::Figure fig(3, static_cast<int>(tasks.size()));
  fig.set_title(
      "Evaluation return (mean, min-max over seeds)\nbelow, per interval, mean over seeds: R_S "
      "per step (robot tasks),\ntask return per training episode");
  for (size_t ti = 0; ti < tasks.size(); ++ti) {
    const std::string& task = tasks[ti];
    json tj = {{"success_bar", success_bar[task]}, {"methods", json::object()}};
    std::vector<double> reach;
    for (const auto& r : SplitList(o.reach_text)) reach.push_back(std::stod(r));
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
    common::Panel& train_panel = fig.panel(2, static_cast<int>(ti));
    train_panel.x_label = "env steps";
    train_panel.y_label = "task return per training episode";
    train_panel.x_range.min = 0;
    for (const auto& m : methods) {
      std::vector<Curve> curves;
      std::vector<double> walls, finals, areas;
      std::vector<common::CsvTable> trains;  // each run's train.csv, read once
      json partial = json::array();          // runs started but not finished: listed, not counted
      for (const uint64_t s : seeds) {
        const Run r{task, m, s, fs::path(out) / task / m.name / ("seed" + std::to_string(s))};
        if (!fs::exists(r.done())) {
          if (const json p = PartialRun(r); !p.is_null()) partial.push_back(p);
          continue;
        }
        curves.push_back(
            SnapToGrid(ReadEvalCurve(r.dir / "eval.csv"), static_cast<double>(eval_freq)));
        if (curves.back().step.empty()) {
          curves.pop_back();
          continue;
        }
        trains.push_back(common::ReadCsv(r.dir / "train.csv"));
        walls.push_back(json::parse(std::ifstream(r.done())).at("wall_s").get<double>());
        finals.push_back(curves.back().value.back());
        areas.push_back(NormalisedArea(curves.back()));
      }
      if (!partial.empty()) {
        tj["unfinished_runs"][m.name] = partial;
        summary["complete"] = false;
      }
      if (curves.empty()) continue;
      const SeedBand band = Aggregate(curves);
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
          const auto s = StepsToReach(c, thr);
          per_seed.push_back(s ? json(*s) : json(nullptr));
        }
        to_reach[fmt::format("{:g}", thr)] = per_seed;
      }
      mj["steps_to_reach"] = to_reach;
      // Per evaluation interval, mean over seeds: R_S per step of the training episodes, and the
      // task return per training episode (tens of episodes per seed, where an evaluation point
      // averages a few, so it is the steadier measure of progress).
      std::vector<double> interval_end, rs_y, tr_y;
      json per_interval = json::array();
      double last_from = 0, last_to = 0;
      for (size_t i = 0; i + 1 < band.step.size(); ++i) {
        const double from = band.step[i], to = band.step[i + 1];
        double sum = 0;
        int n = 0;
        std::vector<double> means;
        std::vector<int> episodes;
        for (const auto& train : trains) {
          const double v = PerStepMean(train, "stab_return", from, to);
          if (std::isfinite(v)) sum += v, ++n;
          const EpisodeMean e = MeanPerEpisode(train, "return", from, to);
          means.push_back(e.mean);
          episodes.push_back(e.episodes);
        }
        interval_end.push_back(to);
        rs_y.push_back(n > 0 ? sum / n : NAN);
        json ij = MeanStd(means);
        ij["from_step"] = from;
        ij["to_step"] = to;
        ij["episodes_per_seed"] = episodes;
        tr_y.push_back(ij["mean"].get<double>());
        per_interval.push_back(ij);
        last_from = from, last_to = to;
      }
      std::vector<double> rs_last, rt_last;
      for (const auto& train : trains) {
        rs_last.push_back(PerStepMean(train, "stab_return", last_from, last_to));
        rt_last.push_back(PerStepMean(train, "return", last_from, last_to));
      }
      mj["last_interval"] = {{"from_step", last_from},
                             {"to_step", last_to},
                             {"r_s_per_step", MeanStd(rs_last)},
                             {"r_t_per_step", MeanStd(rt_last)}};
      mj["training_task_return_per_episode"] = per_interval;
      tj["methods"][m.name] = mj;
      const std::string label =
          m.name == "flam" ? "FLAM" : (m.name == "tdmpc2" ? "TD-MPC2" : "TD-MPC2, " + m.name);
      top.series.push_back({.label = label, .x = band.step, .y = band.mean});
      top.bands.push_back({.label = label, .x = band.step, .lo = band.min, .hi = band.max});
      bottom.series.push_back({.label = label, .x = interval_end, .y = rs_y});
      train_panel.series.push_back({.label = label, .x = interval_end, .y = tr_y});
    }
    bool any_rs = false;
    for (const auto& sr : bottom.series) {
      for (double y : sr.y) any_rs |= std::isfinite(y);
    }
    if (!any_rs) {
      bottom.title = flam::tasks::FindTask(task).def->kind == flam::tasks::Kind::kControl
                         ? "no R_S: " + task + " is not a robot task"
                         : "no R_S logged (no train.csv with stab_return)";
    }
    double max_step = 0;
    for (const auto& sr : top.series) {
      for (double x : sr.x) max_step = std::max(max_step, x);
    }
    if (const auto it = o.references.find(task); it != o.references.end()) {
      for (const auto& ref : it->second) {
        const ReferenceBand b = ref.band.Until(max_step);
        top.series.push_back({.label = ref.label, .x = b.step, .y = b.mean});
        top.bands.push_back({.label = ref.label, .x = b.step, .lo = b.min, .hi = b.max});
        tj["references"][ref.label] = {
            {"seeds", b.seeds}, {"step", b.step}, {"mean", b.mean}, {"min", b.min}, {"max", b.max}};
      }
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
  std::cout << summary.dump(2) << std::endl;
  try {
    common::SavePng(fig, fs::path(out) / "learning.png", 640 * static_cast<int>(tasks.size()),
                    1200);
    spdlog::info("wrote {}/summary.json and {}/learning.png", out, out);
  } catch (const common::PlotUnavailable& e) {
    spdlog::warn("wrote {}/summary.json; {}", out, e.what());
  }
  return summary;
}

}  // namespace flam::bench
