// Shape of the motion prior: network size and diffusion settings. Stored inside every model file.
#pragma once

#include <string>

#include "common/config.h"

namespace flam::reward_service {

struct NetworkConfig {
  int frames = 145;  // window length l_s (paper Table I)
  int patch = 5;     // frames per token; frames must be a multiple
  int d_model = 256;
  int layers = 4;
  int heads = 4;
  int ffn = 512;
  int time_dim = 128;

  template <class V>
  void Visit(V& v) {
    v.Field("frames", frames, "window length in frames (50 Hz)", common::Range<int>{16, 1000});
    v.Field("patch", patch, "frames per transformer token", common::Range<int>{1, 29});
    v.Field("d_model", d_model, "transformer width", common::Range<int>{16, 1024});
    v.Field("layers", layers, "transformer layers", common::Range<int>{1, 16});
    v.Field("heads", heads, "attention heads", common::Range<int>{1, 16});
    v.Field("ffn", ffn, "feed-forward width", common::Range<int>{16, 4096});
    v.Field("time_dim", time_dim, "sinusoidal diffusion-time embedding size",
            common::Range<int>{8, 512});
  }
};

struct DiffusionConfig {
  int train_steps = 100;  // T of the cosine schedule
  int sample_steps = 8;   // DDIM steps at inference (issue: default <= 10)

  template <class V>
  void Visit(V& v) {
    v.Field("train_steps", train_steps, "diffusion steps T of the cosine schedule",
            common::Range<int>{2, 4000});
    v.Field("sample_steps", sample_steps, "DDIM steps at inference", common::Range<int>{1, 100});
  }
};

}  // namespace flam::reward_service
