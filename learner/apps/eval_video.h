// flam-train-local's evaluation videos: the first episode of every `every`-th evaluation round,
// rendered off screen into work_dir/videos/step-<env steps>.mp4 (docs/render.md). A failure to
// render turns the videos off with one warning; training goes on.
#pragma once

#include <filesystem>
#include <memory>

#include "actors/sim/env.h"
#include "common/config.h"
#include "learner/train/trainer.h"

namespace flam::render {
class EpisodeRecorder;
}

namespace flam::learner {

// flam-train-local's keys for them (top level, like the actor's actor.video_*).
struct EvalVideoSettings {
  int video_every = 0;  // record every N-th evaluation round (0: none)
  int video_width = 640;
  int video_height = 480;

  template <class V>
  void Visit(V& v) {
    using common::Range;
    v.Field(
        "video_every", video_every,
        "write an MP4 of the first episode of every N-th evaluation to work_dir/videos (0: none)",
        Range<int>{0, 1'000'000});
    v.Field("video_width", video_width, "evaluation video width (even)", Range<int>{16, 8192});
    v.Field("video_height", video_height, "evaluation video height (even)", Range<int>{16, 8192});
  }
};

class EvalVideo final : public EvalObserver {
 public:
  // `env` is the trainer's env (its state is what is drawn). Throws std::invalid_argument for odd
  // sizes.
  EvalVideo(const sim::Env& env, const std::filesystem::path& work_dir,
            const EvalVideoSettings& settings);
  ~EvalVideo() override;

  bool BeginEpisode(int64_t round, int64_t step) override;
  void Frame(int t, double reward, double episode_return) override;
  void EndEpisode() override;

 private:
  const sim::Env& env_;
  std::filesystem::path dir_;
  EvalVideoSettings settings_;
  std::unique_ptr<render::EpisodeRecorder> recorder_;
};

}  // namespace flam::learner
