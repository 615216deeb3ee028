// A trajectory segment's labelled form (flam/labelled): the one place that says which fields of a
// TrajectorySegment travel on to the learner. The reward service builds every LabelledSegment with
// it; test labellers do too.
#pragma once

#include <cstdint>
#include <string_view>
#include <utility>
#include <vector>

#include "idl/messages.h"

namespace flam::msg {

// What a labeller adds to a segment: per step R_S, R and the similar-joint count, and the Eq. 7
// constants R was computed with (docs/reward.md §8).
struct SegmentLabelsWire {
  std::vector<float> stab_reward;
  std::vector<float> reward;
  std::vector<uint8_t> similar_joints;
  float lambda = 0;
  float expected_return = 0;     // q
  float max_episode_length = 0;  // l_e
  std::string_view prior_version;
};

// The segment's header, actor, sizes, flags, observations, actions and task rewards (the robot
// poses stay behind) with `labels`. Moves the observations and actions out of `s`. The prior
// version is cut to the wire's 64 characters.
inline LabelledSegment LabelledFrom(TrajectorySegment&& s, SegmentLabelsWire labels) {
  LabelledSegment o;
  o.actor_id(s.actor_id());
  o.header(s.header());
  o.segment_send_time_ns(s.header().send_time_ns());
  o.env_index(s.env_index());
  o.n_steps(s.n_steps());
  o.obs_dim(s.obs_dim());
  o.action_dim(s.action_dim());
  o.last_in_episode(s.last_in_episode());
  o.terminated(s.terminated());
  o.truncated(s.truncated());
  o.eval(s.eval());
  o.lambda(labels.lambda);
  o.expected_return(labels.expected_return);
  o.max_episode_length(labels.max_episode_length);
  o.prior_version(std::string(labels.prior_version.substr(0, 64)));
  o.obs(std::move(s.obs()));
  o.action(std::move(s.action()));
  o.task_reward(std::move(s.task_reward()));
  o.stab_reward(std::move(labels.stab_reward));
  o.reward(std::move(labels.reward));
  o.similar_joints(std::move(labels.similar_joints));
  return o;
}

}  // namespace flam::msg
