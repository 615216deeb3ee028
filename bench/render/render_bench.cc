#include "bench/render/render_bench.h"

#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <vector>

#include "actors/sim/registry.h"
#include "actors/sim/rng.h"
#include "common/seed.h"
#include "render/episode/episode_recorder.h"
#include "render/episode/episode_video.h"
#include "render/scene_renderer.h"
#include "render/video_writer.h"

namespace flam::bench {
namespace {

// CPU time of the whole process: the software rasteriser may run threads of its own.
double CpuSeconds() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

// States of random-action episodes of `env`, `count` rows in all, and the CPU seconds per env
// step it took to play them (the baseline).
render::EpisodeStates CollectStates(sim::Env& env, int count, uint64_t seed, double& step_s) {
  render::EpisodeStates all;
  all.nq = env.model().nq;
  sim::Rng rng;
  rng.Seed(common::DeriveSeed(seed, {1}));
  double spent = 0;
  int steps = 0;
  for (uint64_t k = 0; static_cast<int>(all.rows()) < count; ++k) {
    const double t0 = CpuSeconds();
    const render::EpisodeStates ep =
        render::PlayEpisode(env, common::DeriveSeed(seed, {k}), 0,
                            [&](std::span<const float>, bool, std::span<float> a) {
                              for (float& x : a) x = static_cast<float>(rng.Uniform(-1, 1));
                            });
    spent += CpuSeconds() - t0;
    steps += static_cast<int>(ep.steps());
    all.qpos.insert(all.qpos.end(), ep.qpos.begin(), ep.qpos.end());
  }
  all.qpos.resize(static_cast<size_t>(count) * all.nq);
  step_s = spent / std::max(steps, 1);
  return all;
}

}  // namespace

nlohmann::json MeasureRendering(const RenderBenchOptions& o) {
  auto env = sim::MakeEnv(o.task);
  const mjModel& model = env->model();
  double step_s = 0;
  const render::EpisodeStates states = CollectStates(*env, o.frames, o.seed, step_s);
  render::SceneRenderer renderer(model,
                                 render::EpisodeRenderSettings(env->spec(), o.width, o.height));
  const render::VideoSettings vs = render::EpisodeVideoSettings(env->spec());
  sim::DataPtr data = sim::MakeData(model);
  const auto mp4 = std::filesystem::temp_directory_path() /
                   ("flam-bench-render-" + std::to_string(::getpid()) + ".mp4");

  double best_render = std::numeric_limits<double>::infinity(), best_encode = best_render;
  render::Image frame;
  std::vector<render::Image> frames(static_cast<size_t>(o.frames));
  for (int rep = 0; rep < o.repeats; ++rep) {
    double t0 = CpuSeconds();
    for (int f = 0; f < o.frames; ++f) {
      std::copy_n(&states.qpos[static_cast<size_t>(f) * states.nq], states.nq, data->qpos);
      mj_forward(&model, data.get());
      const auto caption = render::FrameCaption({{"task", o.task}}, f, 0.5, 0.5 * f);
      renderer.Render(*data, caption, {}, frames[static_cast<size_t>(f)]);
    }
    best_render = std::min(best_render, (CpuSeconds() - t0) / o.frames);
    t0 = CpuSeconds();
    {
      render::VideoWriter video(mp4, o.width, o.height, vs);
      for (const auto& img : frames) video.Write(img);
      video.Close();
    }
    best_encode = std::min(best_encode, (CpuSeconds() - t0) / o.frames);
  }
  const auto file_bytes = std::filesystem::file_size(mp4);
  std::filesystem::remove(mp4);
  const double frame_s = best_render + best_encode;
  const int episode_frames = env->spec().max_episode_steps + 1;
  nlohmann::json out = {
      {"task", o.task},
      {"width", o.width},
      {"height", o.height},
      {"frames", o.frames},
      {"repeats", o.repeats},
      {"render_cpu_s_per_frame", best_render},
      {"encode_cpu_s_per_frame", best_encode},
      {"render_frames_per_s", 1.0 / best_render},
      {"encode_frames_per_s", 1.0 / best_encode},
      {"recorded_frames_per_s", 1.0 / frame_s},
      {"baseline_env_step_cpu_s", step_s},
      {"frame_cost_in_env_steps", frame_s / step_s},
      {"mp4_bytes_per_frame", static_cast<double>(file_bytes) / o.frames},
      {"episode_frames", episode_frames},
      {"video_cpu_s_per_full_episode", frame_s * episode_frames},
  };
  if (o.run_wall_s > 0) {
    out["run_wall_s"] = o.run_wall_s;
    out["one_video_share_of_run"] = frame_s * episode_frames / o.run_wall_s;
  }
  return out;
}

}  // namespace flam::bench
