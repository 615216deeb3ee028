// flam-actor's configuration: the `actor` section of the shared run file, plus the `run` and
// `transport` sections every process reads. The other processes' sections are ignored.
#pragma once

#include <cstdint>
#include <string>

#include "common/config.h"
#include "common/run_config.h"
#include "transport/transport.h"

namespace flam::actor {

struct ActorSettings {
  uint32_t id = 0;               // --actor-id; unique per run
  int envs = 1;                  // environments stepped in turn by the one stepping thread
  std::string acting = "prior";  // policy prior (cheap) or MPPI planning (~0.4 s/step at 5M)
  int queue_segments = 16;       // bounded queue between the stepping loop and the writer thread
  int threads = 1;               // torch threads for acting (many actors share a host's cores)
  std::string assets_dir;        // Humanoid-Bench assets; "": the built-in models
  int64_t max_env_steps = 0;     // stop after this many env steps (0: run until stopped)
  double max_steps_per_s = 100;  // pace: at most this many steps per second (0: unpaced)
  uint64_t episode_id_base = 0;  // first episode id (0: from the clock, see actor.h)
  int wait_for_readers = 0;      // segment readers to wait for before stepping (0: none)
  bool eval = false;             // --eval: evaluation episodes with the current weights
  int episodes = 10;             // --episodes: evaluation episodes before exiting
  std::string video_dir;         // --eval: MP4s of the first evaluation episodes here ("": none)
  int video_episodes = 1;        // evaluation episodes recorded (env 0's first ones)
  int video_width = 640;
  int video_height = 480;
  double flush_timeout_s = 10;  // shutdown: bound on publishing the last segments and acks
  int status_period_ms = 1000;
  int recent_returns = 20;
  double stale_weights_s = 30;  // behind the learner's newest weights this long: logged, flagged
  uint32_t max_version_jump = 100'000;  // newer weights this far ahead of the applied are refused

  template <class V>
  void Visit(V& v) {
    using common::Range;
    v.Field("id", id, "actor id (unique per run; --actor-id)");
    v.Field("envs", envs, "environments run by this actor", Range<int>{1, 256});
    v.Choice("acting", acting, "how actions are chosen once weights arrive", {"prior", "mppi"});
    v.Field("queue_segments", queue_segments, "segments queued for the writer thread at most",
            Range<int>{1, 4096});
    v.Field("threads", threads, "torch threads used for acting", Range<int>{1, 1024});
    v.Field("assets_dir", assets_dir,
            "Humanoid-Bench assets directory, to run on its own models (empty: the built-in "
            "models, which cover every task)");
    v.Field("max_env_steps", max_env_steps, "stop after this many env steps (0: never)",
            Range<int64_t>{0, int64_t{1} << 50});
    v.Field("max_steps_per_s", max_steps_per_s,
            "env steps per second at most, all envs together (0: unpaced); leaves cores to the "
            "learner on a small host",
            Range<double>{0, 1e9});
    v.Field("episode_id_base", episode_id_base,
            "first episode id (0: milliseconds since the epoch x 2^20, unique across restarts)");
    v.Field("wait_for_readers", wait_for_readers,
            "segment readers (reward services) to wait for before the first step (0: start at "
            "once; segments written before a reader joins are kept only kSegmentHistory deep)",
            Range<int>{0, 1024});
    v.Field("eval", eval, "run evaluation episodes with the current weights, then exit (--eval)");
    v.Field("episodes", episodes, "evaluation episodes to run (--episodes)",
            Range<int>{1, 1'000'000});
    v.Field("video_dir", video_dir,
            "with --eval: write an MP4 of the first evaluation episode(s) here, named "
            "step-<the learner's env steps>.mp4 (\"\": none; docs/render.md)");
    v.Field("video_episodes", video_episodes, "evaluation episodes recorded when video_dir is set",
            Range<int>{1, 1000});
    v.Field("video_width", video_width, "evaluation video width (even)", Range<int>{16, 8192});
    v.Field("video_height", video_height, "evaluation video height (even)", Range<int>{16, 8192});
    v.Field("flush_timeout_s", flush_timeout_s,
            "shutdown: seconds to keep publishing the last segments and await their acks",
            Range<double>{0, 3600});
    v.Field("status_period_ms", status_period_ms, "status publication period (ms)",
            Range<int>{50, 600'000});
    v.Field("recent_returns", recent_returns, "episode returns kept in the status",
            Range<int>{1, static_cast<int>(msg::kMaxRecentReturns)});
    v.Field("stale_weights_s", stale_weights_s,
            "seconds an actor may act with weights older than the newest the learner published "
            "(its status) before it logs it and flags weights_stale",
            Range<double>{0.1, 1e9});
    v.Field("max_version_jump", max_version_jump,
            "weights more than this many versions ahead of the applied ones are refused as forged "
            "(a real learner publishes one version per few dozen updates)",
            Range<uint32_t>{1, 4'000'000'000u});
  }
};

struct ActorProcessConfig {
  common::RunSection run;
  transport::TransportConfig transport;
  ActorSettings actor;

  template <class V>
  void Visit(V& v) {
    v.Section("run", run);
    v.Section("transport", transport);
    v.Section("actor", actor);
    common::IgnoreOtherSections(v, {"run", "transport", "actor"});
  }
};

}  // namespace flam::actor
