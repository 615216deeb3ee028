#include "learner/service/run_log.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "common/atomic_file.h"
#include "common/log.h"
#include "common/plot.h"

namespace flam::learner {
namespace {

constexpr int kCurveWidth = 1400;
constexpr int kCurveHeight = 560;

// Round-trip text of a double (CsvWriter::RowText takes preformatted cells).
std::string Num(double v) { return fmt::format("{}", v); }

// A loss cell: empty before the first update (ReadCsv and the plot treat it as missing).
std::string Loss(const std::optional<UpdateStats>& losses, double UpdateStats::*field) {
  return losses ? Num((*losses).*field) : std::string();
}

}  // namespace

const std::vector<std::string>& RunLog::Columns() {
  static const std::vector<std::string> columns = {
      "env_steps",       "updates",        "actor",       "episode",          "length",
      "return",          "task_return",    "stab_return", "stab_share",       "eval",
      "weights_version", "policy_version", "staleness",   "consistency_loss", "reward_loss",
      "value_loss",      "pi_loss",        "total_loss",  "elapsed_s"};
  return columns;
}

RunLog::RunLog(const std::filesystem::path& run_dir, bool append, int64_t keep_rows)
    : curve_path_(run_dir / "learning_curve.png") {
  const auto csv_path = run_dir / "log.csv";
  const bool existing = append && std::filesystem::exists(csv_path);
  if (existing && keep_rows >= 0) {
    // Header + the first keep_rows lines, written beside and renamed over.
    std::ifstream in(csv_path);
    std::string text, line;
    int64_t kept = -1;  // the header is line -1
    while (kept < keep_rows && std::getline(in, line)) {
      text += line + "\n";
      ++kept;
    }
    const bool longer = static_cast<bool>(std::getline(in, line));
    in.close();
    if (longer) {
      common::WriteFileAtomically(csv_path, text);
      spdlog::info("{}: kept the {} rows of the checkpoint; the episodes after it are logged again",
                   csv_path.string(), kept);
    }
  }
  if (existing) {
    const common::CsvTable table = common::ReadCsv(csv_path);
    const int steps = table.Column("env_steps"), ret = table.Column("return"),
              task = table.Column("task_return"), loss = table.Column("total_loss"),
              eval = table.Column("eval");
    if (steps >= 0 && ret >= 0 && task >= 0 && loss >= 0 && eval >= 0) {
      for (const auto& row : table.rows) {
        points_.push_back({row[steps], row[ret], row[task], row[loss], row[eval] == 1.0});
      }
    }
  }
  csv_ = std::make_unique<common::CsvWriter>(csv_path, Columns(), existing);
}

void RunLog::Add(const EpisodeRecord& r) {
  const EpisodeTotals& t = r.totals;
  const int64_t staleness =
      std::max<int64_t>(0, static_cast<int64_t>(r.weights_version) - t.policy_version);
  std::lock_guard lock(mu_);
  csv_->RowText({Num(static_cast<double>(r.env_steps)), Num(static_cast<double>(r.updates)),
                 std::to_string(r.actor), std::to_string(r.episode), std::to_string(t.steps),
                 Num(t.reward), Num(t.task_reward), Num(t.stab_reward), Num(t.StabShare()),
                 t.eval ? "1" : "0", std::to_string(r.weights_version),
                 std::to_string(t.policy_version), std::to_string(staleness),
                 Loss(r.losses, &UpdateStats::consistency_loss),
                 Loss(r.losses, &UpdateStats::reward_loss),
                 Loss(r.losses, &UpdateStats::value_loss), Loss(r.losses, &UpdateStats::pi_loss),
                 Loss(r.losses, &UpdateStats::total_loss), Num(r.elapsed_s)});
  points_.push_back({static_cast<double>(r.env_steps), t.reward, t.task_reward,
                     r.losses ? r.losses->total_loss : std::nan(""), t.eval});
}

size_t RunLog::rows() const {
  std::lock_guard lock(mu_);
  return points_.size();
}

bool RunLog::WriteCurve() const {
  common::Figure figure(1, 2);
  figure.set_title("FLAM learner: " + curve_path_.parent_path().string());
  common::Panel& returns = figure.panel(0, 0);
  returns.title = "episode return";
  returns.x_label = "env steps ingested";
  returns.y_label = "return";
  common::Panel& loss = figure.panel(0, 1);
  loss.title = "TD-MPC2 total loss (latest update)";
  loss.x_label = "env steps ingested";
  loss.y_label = "loss";
  common::Series train_r{.label = "train R (trained on)"};
  common::Series train_t{.label = "train R_T (task)"};
  common::Series eval_t{.label = "eval R_T (task)"};
  common::Series total{.label = "total loss"};
  {
    std::lock_guard lock(mu_);
    for (const Point& p : points_) {
      if (p.eval) {
        eval_t.x.push_back(p.env_steps);
        eval_t.y.push_back(p.task_reward);
        continue;
      }
      train_r.x.push_back(p.env_steps);
      train_r.y.push_back(p.reward);
      train_t.x.push_back(p.env_steps);
      train_t.y.push_back(p.task_reward);
      total.x.push_back(p.env_steps);
      total.y.push_back(p.total_loss);
    }
  }
  returns.series = {train_r, train_t, eval_t};
  loss.series = {total};
  try {
    common::SavePng(figure, curve_path_, kCurveWidth, kCurveHeight);
  } catch (const common::PlotUnavailable& e) {
    common::WarnOnce("learner.plot", e.what());  // log.csv holds the same numbers
    return false;
  } catch (const std::exception& e) {
    spdlog::warn("learning curve not written: {}", e.what());
    return false;
  }
  spdlog::info("learning curve ({} episodes) written to {}", train_r.x.size() + eval_t.x.size(),
               curve_path_.string());
  return true;
}

}  // namespace flam::learner
