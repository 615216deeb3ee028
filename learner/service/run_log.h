// The learner's run log: run_dir/log.csv, one flushed row per finished episode, and the PNG
// learning curve drawn from those rows (run_dir/learning_curve.png; common/plot.h). A resumed run
// appends to the CSV and draws the rows already in it. Loss cells are empty before the first
// update.
//
// Thread-safe: the ingest thread adds rows while another thread (SIGUSR1, the end of the run)
// draws the curve.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "common/csv.h"
#include "learner/service/ingest.h"
#include "learner/tdmpc2/agent.h"

namespace flam::learner {

// One finished episode as the CSV reports it.
struct EpisodeRecord {
  int64_t env_steps = 0;  // env steps ingested when the episode's last segment arrived
  int64_t updates = 0;
  uint32_t actor = 0;
  uint64_t episode = 0;
  EpisodeTotals totals;
  uint32_t weights_version = 0;       // newest version the learner had published
  std::optional<UpdateStats> losses;  // of the latest applied update (none before the first)
  double elapsed_s = 0;
};

class RunLog {
 public:
  // The CSV's columns, in order.
  static const std::vector<std::string>& Columns();

  // Creates run_dir/log.csv, or with `append` extends it (reading its rows back for the curve),
  // first cutting it to its first `keep_rows` rows when it has more (a resume: the rows logged
  // after the checkpoint will be logged again; < 0 keeps every row). Throws std::runtime_error when
  // the file cannot be written or has other columns.
  RunLog(const std::filesystem::path& run_dir, bool append, int64_t keep_rows = -1);

  void Add(const EpisodeRecord& record);
  size_t rows() const;

  // Writes run_dir/learning_curve.png (atomically). Returns false, logging why, on failure.
  bool WriteCurve() const;
  std::filesystem::path curve_path() const { return curve_path_; }

 private:
  struct Point {
    double env_steps, reward, task_reward, total_loss;
    bool eval;
  };
  mutable std::mutex mu_;  // guards everything below
  std::unique_ptr<common::CsvWriter> csv_;
  std::vector<Point> points_;
  std::filesystem::path curve_path_;
};

}  // namespace flam::learner
