// The actor process (flam-actor): runs `envs` environments of the run's task, acts with the newest
// weights the learner published (policy prior or MPPI; seeded uniform random actions before the
// first weights and while they say act_randomly), and publishes the episodes as TrajectorySegments
// of l_s steps (actors/actor/segment_builder.h) to flam/segments.
//
// Threads: the stepping thread (Run) owns the environments, builders and acting policies; a
// weights thread (weights_receiver.h) turns weights into policies that Run swaps in between env
// steps; a writer thread publishes segments from a bounded queue (a full queue makes stepping
// wait; Write back-pressure is retried and counted, never dropped before shutdown); the status
// publisher reports once a second.
//
// Identity and seeds: episode ids are unique per actor across restarts (episode_id_base, default
// milliseconds since the epoch x 2^20, plus the actor's episode counter), so the learner's
// (actor, episode, segment) de-duplication never mistakes a restarted actor's data for a re-send.
// Env seeds derive from (run seed, actor id, env index, that env's episode counter) and go into
// every segment header, so an episode is reproducible from its header alone.
//
// Shutdown (SIGINT/SIGTERM, max_env_steps, or the last --eval episode): stepping stops, every
// running episode's unpublished steps go out as its last segment (truncated), the writer keeps
// trying for flush_timeout_s and waits (within the same bound) for acknowledgments.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "actors/actor/actor_config.h"
#include "common/metrics.h"
#include "transport/transport.h"

namespace flam::actor {

// Env seed of episode `episode_counter` (per env, from 0) of env `env_index`; evaluation episodes
// use a stream of their own.
uint64_t EpisodeSeed(uint64_t run_seed, uint32_t actor_id, uint32_t env_index,
                     uint64_t episode_counter, bool eval);

// The first episode id: `configured`, or (0) milliseconds since the epoch x 2^20 (ids then grow
// across restarts of the same actor id; 2^20 episodes per process life before they could meet
// the next start's).
uint64_t EpisodeIdBase(uint64_t configured);

struct ActorStats {
  int64_t env_steps = 0;
  int64_t episodes = 0;  // episodes that ended (terminated or truncated by the env)
  int64_t segments_sent = 0;
  int64_t segments_dropped = 0;  // given up at shutdown after flush_timeout_s
  int64_t publish_blocked = 0;   // writes retried after back-pressure
  uint32_t weights_version = 0;  // newest applied
};

class Actor {
 public:
  // Builds the environments (throws sim::EnvError for a bad task or assets) and the DDS entities.
  // `registry` must outlive the actor.
  Actor(const ActorProcessConfig& config, std::shared_ptr<transport::Participant> participant,
        common::MetricsRegistry& registry);
  ~Actor();
  Actor(const Actor&) = delete;
  Actor& operator=(const Actor&) = delete;

  int obs_dim() const;
  int action_dim() const;

  // Steps until shutdown, max_env_steps or the last evaluation episode, then flushes (see above).
  ActorStats Run();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// flam-actor's body after the config is loaded: participant, --metrics-port endpoint (port < 0:
// none), the actor. Returns the exit code (0 after a clean stop).
int RunActorProcess(const ActorProcessConfig& config, int metrics_port,
                    const std::string& metrics_bind);

}  // namespace flam::actor
