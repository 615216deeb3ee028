// flam-prior-train's engine: builds the corpus, fits the normalisation, trains the conditional
// diffusion denoiser on (corrupted condition, clean target) windows, evaluates on the held-out
// trials and writes one model file.
#pragma once

#include <cstdint>
#include <string>

#include "common/config.h"
#include "reward_service/prior/corruption.h"
#include "reward_service/prior/dataset.h"
#include "reward_service/prior/prior_config.h"
#include "reward_service/prior/stable_windows.h"
#include "reward_service/reward/stabilizing_reward.h"

namespace flam::reward_service {

struct TrainConfig {
  std::string mocap_dir = "../shared/mocap";
  std::string output = "prior.flamprior";
  std::string version = "flam-prior-cmu-v2";
  double skeleton_height = 1.78;   // m; legs match the H1 (pelvis -> ankle 0.974 m, h1_pos.xml)
  std::string skeleton_rest_file;  // optional SMPL-X rest joints (Skeleton::FromRestJointsFile)
  int steps = 4000;
  int batch = 32;
  double lr = 3e-4;
  double lr_min = 1e-5;
  int warmup = 200;
  double weight_decay = 0.01;
  double grad_clip = 1.0;
  int threads = 1;
  uint64_t seed = 1;
  double p_short = 0.1;
  int log_every = 50;
  int checkpoint_every = 500;
  int eval_windows = 48;
  NetworkConfig network;
  DiffusionConfig diffusion;
  CorpusConfig corpus;
  CorruptionConfig corruption;
  StableWindowsConfig stable;
  RewardConfig reward;  // used for the held-out separation report only

  template <class V>
  void Visit(V& v) {
    v.Field("mocap_dir", mocap_dir, "folder holding the mocap folders");
    v.Field("output", output, "model file to write");
    v.Field("version", version, "prior version string written into the model");
    v.Field("skeleton_height", skeleton_height, "body height of the skeleton (m)",
            common::Range<double>{0.5, 2.5});
    v.Field("skeleton_rest_file", skeleton_rest_file,
            "rest joints 'name x y z' in the SMPL-X frame (empty: Winter proportions)");
    v.Field("steps", steps, "optimizer steps", common::Range<int>{0, 10'000'000});
    v.Field("batch", batch, "windows per step", common::Range<int>{1, 4096});
    v.Field("lr", lr, "peak learning rate (AdamW)", common::Range<double>{1e-7, 1});
    v.Field("lr_min", lr_min, "final learning rate of the cosine decay",
            common::Range<double>{0, 1});
    v.Field("warmup", warmup, "linear warm-up steps", common::Range<int>{0, 1'000'000});
    v.Field("weight_decay", weight_decay, "AdamW weight decay", common::Range<double>{0, 1});
    v.Field("grad_clip", grad_clip, "gradient norm clip", common::Range<double>{0, 1e6});
    v.Field("threads", threads, "torch intra-op threads", common::Range<int>{1, 256});
    v.Field("seed", seed, "seed of every random stream of the run");
    v.Field("p_short", p_short, "fraction of windows cut short (last segment of an episode)",
            common::Range<double>{0, 1});
    v.Field("log_every", log_every, "steps between progress lines",
            common::Range<int>{1, 1'000'000});
    v.Field("checkpoint_every", checkpoint_every, "steps between model-file checkpoints (0: none)",
            common::Range<int>{0, 10'000'000});
    v.Field("eval_windows", eval_windows, "held-out windows for the final separation report",
            common::Range<int>{0, 100000});
    v.Section("network", network);
    v.Section("diffusion", diffusion);
    v.Section("corpus", corpus);
    v.Section("corruption", corruption);
    v.Section("stable", stable);
    v.Section("reward", reward);
  }
};

// Runs the whole training; returns the held-out report as JSON. Throws on bad input.
std::string TrainPrior(const TrainConfig& config);

}  // namespace flam::reward_service
