#include "tests/transport/test_samples.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>

namespace flam::transport::testing {
namespace {

msg::SampleHeader MakeHeader(uint32_t actor_id, uint32_t segment_index) {
  msg::SampleHeader h;
  h.format_version(msg::kFormatVersion);
  h.episode_id(1000 + actor_id);
  h.segment_index(segment_index);
  h.first_step(uint64_t{segment_index} * kSegmentSteps);
  h.policy_version(7);
  h.seed(0xF1A3'0000'0000'0000ull + actor_id);
  h.task_id("h1-walk-v0");
  return h;
}

// Values in [-1, 1] so that the same pattern is a valid action.
float Pattern(uint32_t a, uint32_t b, size_t i) {
  return static_cast<float>(static_cast<int64_t>((i * 7 + a * 13 + b * 31) % 2001) - 1000) /
         1000.0f;
}

}  // namespace

float SegmentObsValue(uint32_t actor_id, uint32_t segment_index, size_t i) {
  return Pattern(actor_id, segment_index, i) * 3.0f;
}

float WeightValue(uint32_t version, size_t i) { return Pattern(version, 5, i) * 0.01f; }

msg::TrajectorySegment MakeSegment(uint32_t actor_id, uint32_t segment_index, uint32_t n_steps,
                                   uint32_t obs_dim, uint32_t action_dim) {
  msg::TrajectorySegment s;
  s.actor_id(actor_id);
  s.header(MakeHeader(actor_id, segment_index));
  s.env_index(actor_id % 3);
  s.n_steps(n_steps);
  s.obs_dim(obs_dim);
  s.action_dim(action_dim);
  s.pose_dim(msg::kRobotPoseDim);
  s.last_in_episode(segment_index % 5 == 4);
  s.terminated(segment_index % 10 == 4);
  s.truncated(false);
  s.eval(actor_id == 0);
  s.obs().resize(size_t{n_steps + 1} * obs_dim);
  for (size_t i = 0; i < s.obs().size(); ++i)
    s.obs()[i] = SegmentObsValue(actor_id, segment_index, i);
  s.action().resize(size_t{n_steps} * action_dim);
  for (size_t i = 0; i < s.action().size(); ++i)
    s.action()[i] = Pattern(actor_id, segment_index + 1, i);
  s.task_reward().resize(n_steps);
  for (size_t i = 0; i < n_steps; ++i) s.task_reward()[i] = 0.5f + Pattern(actor_id, 2, i);
  s.pose().resize(size_t{n_steps + 1} * msg::kRobotPoseDim);
  for (size_t i = 0; i < s.pose().size(); ++i) s.pose()[i] = Pattern(actor_id, 3, i);
  return s;
}

msg::LabelledSegment MakeLabelled(uint32_t actor_id, uint32_t segment_index, uint32_t n_steps,
                                  uint32_t obs_dim, uint32_t action_dim) {
  const msg::TrajectorySegment seg =
      MakeSegment(actor_id, segment_index, n_steps, obs_dim, action_dim);
  msg::LabelledSegment l;
  l.actor_id(actor_id);
  l.header(seg.header());
  l.segment_send_time_ns(1'700'000'000'123'456'789ull);
  l.env_index(seg.env_index());
  l.n_steps(n_steps);
  l.obs_dim(seg.obs_dim());
  l.action_dim(seg.action_dim());
  l.last_in_episode(true);
  l.terminated(false);
  l.truncated(true);
  l.eval(false);
  l.lambda(0.25f);
  l.expected_return(812.5f);
  l.max_episode_length(1000.0f);
  l.prior_version("mlp-prior-v1");
  l.obs(seg.obs());
  l.action(seg.action());
  l.task_reward(seg.task_reward());
  l.stab_reward().resize(n_steps);
  l.reward().resize(n_steps);
  l.similar_joints().resize(n_steps);
  for (uint32_t i = 0; i < n_steps; ++i) {
    l.stab_reward()[i] = 0.1f * static_cast<float>(i);
    l.reward()[i] = l.task_reward()[i] +
                    l.lambda() * l.expected_return() / l.max_episode_length() * l.stab_reward()[i];
    l.similar_joints()[i] = static_cast<uint8_t>(i % 22);
  }
  return l;
}

msg::PolicyWeights MakeWeights(uint32_t version, size_t n_floats) {
  msg::PolicyWeights w;
  w.learner_id(0);
  msg::SampleHeader h;
  h.format_version(msg::kFormatVersion);
  h.policy_version(version);
  h.seed(42);
  h.task_id("h1-walk-v0");
  w.header(h);
  w.learner_updates(100ull * version);
  w.learner_env_steps(5000ull * version);
  w.act_randomly(version == 1);
  w.model_spec(R"({"latent_dim":512,"mlp_dim":512,"horizon":3})");
  const auto first = static_cast<uint32_t>(n_floats * 4 / 5);
  w.tensor_numel({first, static_cast<uint32_t>(n_floats - first)});
  w.data().resize(n_floats);
  for (size_t i = 0; i < n_floats; ++i) w.data()[i] = WeightValue(version, i);
  return w;
}

msg::ProcessStatus MakeStatus(uint32_t process_id) {
  msg::ProcessStatus s;
  s.role("actor");
  s.process_id(process_id);
  msg::SampleHeader h;
  h.format_version(msg::kFormatVersion);
  h.seed(9);
  s.header(h);
  s.host("host-a");
  s.pid(4242);
  s.state("running");
  s.weights_version(3);
  msg::Metric steps;
  steps.name("env_steps_per_s");
  steps.value(48.25);
  msg::Metric rejected;
  rejected.name("rejected.size_mismatch");
  rejected.value(2.0);
  s.metrics({steps, rejected});
  s.recent_returns({12.5f, -3.0f, 800.0f});
  return s;
}

TransportConfig TestConfig(std::string_view dds, std::string_view run) {
  TransportConfig config;
  constexpr std::string_view kSharedMemory = "+shm";
  if (dds.ends_with(kSharedMemory)) {
    dds.remove_suffix(kSharedMemory.size());
    config.shared_memory = true;
  }
  config.dds = std::string(dds);
  config.domain = kTestDomain;
  config.run = std::string(run);
  return config;
}

void ApplyTransportOverrides(TransportConfig& config, const std::vector<std::string>& sets) {
  constexpr std::string_view kPrefix = "transport.";
  for (std::string_view set : sets) {
    if (set.starts_with(kPrefix)) set.remove_prefix(kPrefix.size());
    common::ApplyOverride(config, set);
  }
  common::Validator validator;
  config.Visit(validator);
}

std::string UniqueRunName(std::string_view test_name) {
  // The pid survives a long test name, and 6 characters are left for a suffix ("-other").
  std::string name = fmt::format("t-{}-{}", test_name.substr(0, 48), getpid());
  std::replace_if(
      name.begin(), name.end(), [](char c) { return c == '/'; }, '.');
  return name;
}

}  // namespace flam::transport::testing
