// flam-bench-render's measurements (docs/render.md): what a rendered frame costs on one core at a
// given size (rendering with read-back, H.264 encoding), against the env step of the same task
// measured in the same run, and what an evaluation video therefore costs.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace flam::bench {

struct RenderBenchOptions {
  std::string task = "h1-stand-v0";
  int width = 640;
  int height = 480;
  int frames = 300;  // frames rendered and encoded per repetition
  int repeats = 3;   // interleaved repetitions; the fastest is kept
  uint64_t seed = 1;
  double run_wall_s = 0;  // > 0: also report one video's share of a run of this wall time
};

// Runs the measurement; needs a GlContext current on this thread. The JSON holds per-frame CPU
// seconds (process CPU time: llvmpipe's threads count), frames/s, the env step baseline and their
// ratio, and the cost of a full-length episode's video.
nlohmann::json MeasureRendering(const RenderBenchOptions& options);

}  // namespace flam::bench
