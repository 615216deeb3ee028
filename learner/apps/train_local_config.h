// flam-train-local's config file, in the run file's dialect (deploy/main-job.yaml): the `run`
// section (task, seed, segment_steps: common/run_config.h), the `learner` section (the TD-MPC2 keys
// of learner/tdmpc2/config.h and the trainer's, with lambda and stab_metrics, under flam-learner's
// names), and the `reward` section's prior and Eq. 3-5 constants. The sections of the other
// processes (transport, actor, launch) are ignored, so a run file trains here as it is, provided
// its reward section holds only those keys.
#pragma once

#include <string>
#include <vector>

#include "common/config.h"
#include "common/run_config.h"
#include "learner/apps/episode_labeler.h"
#include "learner/apps/eval_video.h"
#include "learner/train/trainer.h"

namespace flam::learner {

struct TrainLocalFile {
  TrainLocalConfig train;
  FlamRewardSettings flam;
  EvalVideoSettings video;

  struct LearnerKeys {
    TrainLocalFile& f;
    template <class V>
    void Visit(V& v) {
      f.train.Visit(v);
      f.flam.Visit(v);
      f.video.Visit(v);
    }
  };

  template <class V>
  void Visit(V& v) {
    v.Section("run", train.run);
    LearnerKeys learner{*this};
    v.Section("learner", learner);
    v.Section("reward", flam.reward);
    common::IgnoreOtherSections(v, {"run", "learner", "reward"});
  }
};

// Loads `path` ("" for none) with `overrides` (section.key=value). Throws common::ConfigError.
inline TrainLocalFile LoadTrainLocalFile(const std::string& path,
                                         const std::vector<std::string>& overrides = {}) {
  TrainLocalFile f;
  common::LoadConfig(f, path, overrides);
  return f;
}

}  // namespace flam::learner
