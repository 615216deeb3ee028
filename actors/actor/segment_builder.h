// Cuts the steps of one environment's episodes into TrajectorySegments of at most l_s transitions
// that never span two episodes (docs/architecture.md §2): a segment holds the observations and
// robot poses o_t .. o_{t+n} (n + 1 rows, the first repeating the previous segment's last), the
// actions, task rewards, and the header (episode id, segment index, first step, policy version, env
// seed, task id). The last segment of an episode is shorter when the episode length is not a
// multiple of l_s, and carries last_in_episode with terminated/truncated as the env reported them.
//
// A full segment is handed out when the next step arrives (or the episode ends), not at once, so
// that an episode stopped right after a full segment (shutdown, env error) can still mark that
// segment as its last: every published episode ends with a last_in_episode segment.
//
// One builder per environment; not thread-safe (the stepping thread owns it).
#pragma once

#include <cstdint>
#include <deque>
#include <span>
#include <string>

#include "idl/messages.h"

namespace flam::actor {

struct SegmentSource {
  uint32_t actor_id = 0;
  uint32_t env_index = 0;
  std::string task_id;
  int obs_dim = 0;
  int action_dim = 0;
  int segment_steps = 145;  // l_s
};

class SegmentBuilder {
 public:
  // Throws std::invalid_argument for non-positive sizes or an empty task id.
  explicit SegmentBuilder(SegmentSource source);

  // Starts an episode at o_0 with its robot pose. Throws std::logic_error while an episode is
  // running, std::invalid_argument for wrong sizes.
  void BeginEpisode(uint64_t episode_id, uint64_t env_seed, bool eval, std::span<const float> obs,
                    std::span<const float> pose);

  // Records one transition: `action` (in [-1, 1]) taken by weights `policy_version` (0: random)
  // earned `task_reward` and led to o_{t+1} = `obs` with `pose`. `terminated`/`truncated` end the
  // episode. Throws std::logic_error outside an episode, std::invalid_argument for wrong sizes.
  void AddStep(std::span<const float> action, float task_reward, std::span<const float> obs,
               std::span<const float> pose, uint32_t policy_version, bool terminated,
               bool truncated);

  // Ends the running episode before the env did (shutdown, env error): the transitions not yet
  // handed out become its last segment, truncated. Returns false (and just closes the episode)
  // when the episode has no transition at all. No-op returning false outside an episode.
  bool EndEpisodeTruncated();

  bool in_episode() const { return in_episode_; }
  int64_t episode_steps() const { return episode_steps_; }
  double episode_return() const { return episode_return_; }

  // Segments ready to publish, oldest first.
  bool has_ready() const { return !ready_.empty(); }
  size_t ready_count() const { return ready_.size(); }
  msg::TrajectorySegment TakeReady();

 private:
  void StartSegment(std::span<const float> obs, std::span<const float> pose);
  void Finish(bool terminated, bool truncated);

  SegmentSource src_;
  msg::TrajectorySegment current_;
  bool in_episode_ = false;
  bool current_full_ = false;  // current_ has l_s transitions and waits for the next step
  uint64_t episode_id_ = 0;
  uint64_t env_seed_ = 0;
  bool eval_ = false;
  uint32_t next_segment_index_ = 0;
  int64_t episode_steps_ = 0;
  double episode_return_ = 0;
  std::deque<msg::TrajectorySegment> ready_;
};

}  // namespace flam::actor
