// Learning-curve analysis of flam-bench-learning: the evaluation curves of several seeds of one
// method on one task are put on their common evaluation steps and summarised (mean and spread,
// return at fixed steps, area under the curve, steps to reach given returns). Plain C++, no torch.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/csv.h"

namespace flam::bench {

// One run's curve: (env step, mean evaluation return) in step order.
struct Curve {
  std::vector<double> step;
  std::vector<double> value;
};

// Reads flam-train-local's eval.csv (columns step, mean_return). Throws std::runtime_error naming
// the file when it is missing or lacks the columns.
Curve ReadEvalCurve(const std::filesystem::path& eval_csv);

// The trainer evaluates at the first episode end after each multiple of eval_freq, so seeds'
// evaluation steps differ by up to an episode; this puts every point on the multiple it belongs to
// (floor(step / grid) * grid), keeping the last point of a multiple. grid <= 0 leaves it as it is.
Curve SnapToGrid(const Curve& curve, double grid);

// Per-step mean of a train.csv column over the training episodes that ended in (from, to]: the
// column's sum divided by the summed episode lengths (e.g. stab_return -> mean R_S per step).
// NaN when no such episode has a value.
double PerStepMean(const std::filesystem::path& train_csv, const std::string& column,
                   double from_step, double to_step);
// The same over a train.csv already read (`source` names it in errors).
double PerStepMean(const common::CsvTable& train, const std::string& column, double from_step,
                   double to_step, const std::filesystem::path& source = "train.csv");

// Per-episode mean of a train.csv column over the training episodes that ended in (from, to]
// (e.g. return -> the training return per episode, which averages tens of episodes where an
// evaluation averages a few). `episodes` is how many had a value; NaN mean when none.
struct EpisodeMean {
  double mean = 0;
  int episodes = 0;
};
EpisodeMean MeanPerEpisode(const common::CsvTable& train, const std::string& column,
                           double from_step, double to_step,
                           const std::filesystem::path& source = "train.csv");

// Seeds of one method on one task, on the steps every seed was evaluated at.
struct SeedBand {
  std::vector<double> step;
  std::vector<double> mean, min, max, stddev;
  int seeds = 0;
};
// Steps present in every curve (the runs share eval_freq, so these are its multiples up to the
// shortest run). Throws std::invalid_argument when `curves` is empty.
SeedBand Aggregate(const std::vector<Curve>& curves);

// Linear interpolation of the curve at `step` (clamped to its ends); NaN for an empty curve.
double ValueAt(const Curve& curve, double step);

// Mean of the curve over [first step, last step] by the trapezoid rule (the normalised area under
// the curve, in return units); the single value for a one-point curve, NaN for an empty one.
double NormalisedArea(const Curve& curve);

// The first evaluated step at which the curve reaches `threshold`, if any.
std::optional<double> StepsToReach(const Curve& curve, double threshold);

// A published learning curve to draw beside ours: its seeds' mean with the min-max band.
struct ReferenceBand {
  std::vector<double> step, mean, min, max;
  int seeds = 0;
  // The part at steps <= `max_step`, keeping the first point beyond it so that a sparse curve
  // still shows where it goes.
  ReferenceBand Until(double max_step) const;
};

// Reads a published curve. Formats, told apart by the file:
//  - TD-MPC2's results CSV (columns step, reward, seed): one curve per seed; `selector` unused;
//  - a summary CSV with columns task, method, step, mean, min, max (e.g. FLAM's published curves):
//    `selector` "Task/Method" picks the rows;
//  - Humanoid-Bench's JSON logs ({task: {method: {seed_k: {million_steps, return}}}}): `selector`
//    "task/method".
// Throws std::runtime_error naming the file and what is missing.
ReferenceBand ReadReference(const std::filesystem::path& path, const std::string& selector);

}  // namespace flam::bench
