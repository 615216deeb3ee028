#include "transport/cyclone/convert.h"

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastcdr/exceptions/Exception.h>
#include <fmt/format.h>

#include <algorithm>
#include <cstring>

namespace flam::transport::cyclone {
namespace {

// A non-owning C sequence over a vector's buffer (Cyclone only reads it while serializing).
template <class Seq, class Elem>
Seq View(const std::vector<Elem>& v) {
  Seq seq{};
  seq._maximum = static_cast<uint32_t>(v.size());
  seq._length = static_cast<uint32_t>(v.size());
  seq._buffer = const_cast<Elem*>(v.data());
  seq._release = false;
  return seq;
}

// Bounded IDL string (fixed_string<N>) into char[N + 1], always terminated.
template <size_t N, class Fixed>
void CopyString(const Fixed& in, char (&out)[N]) {
  const size_t n = std::min(in.size(), N - 1);
  std::memcpy(out, in.c_str(), n);
  out[n] = '\0';
}

void ToC(const msg::SampleHeader& in, flam_msg_SampleHeader& out) {
  out.format_version = in.format_version();
  out.seq = in.seq();
  out.send_time_ns = in.send_time_ns();
  out.episode_id = in.episode_id();
  out.segment_index = in.segment_index();
  out.first_step = in.first_step();
  out.policy_version = in.policy_version();
  out.seed = in.seed();
  CopyString(in.task_id(), out.task_id);
}

}  // namespace

void ToC(const msg::TrajectorySegment& in, flam_msg_TrajectorySegment& out, ViewScratch&) {
  out.actor_id = in.actor_id();
  ToC(in.header(), out.header);
  out.env_index = in.env_index();
  out.n_steps = in.n_steps();
  out.obs_dim = in.obs_dim();
  out.action_dim = in.action_dim();
  out.pose_dim = in.pose_dim();
  out.last_in_episode = in.last_in_episode();
  out.terminated = in.terminated();
  out.truncated = in.truncated();
  out.eval = in.eval();
  out.obs = View<dds_sequence_float>(in.obs());
  out.action = View<dds_sequence_float>(in.action());
  out.task_reward = View<dds_sequence_float>(in.task_reward());
  out.pose = View<dds_sequence_float>(in.pose());
}

void ToC(const msg::LabelledSegment& in, flam_msg_LabelledSegment& out, ViewScratch&) {
  out.actor_id = in.actor_id();
  ToC(in.header(), out.header);
  out.segment_send_time_ns = in.segment_send_time_ns();
  out.env_index = in.env_index();
  out.n_steps = in.n_steps();
  out.obs_dim = in.obs_dim();
  out.action_dim = in.action_dim();
  out.last_in_episode = in.last_in_episode();
  out.terminated = in.terminated();
  out.truncated = in.truncated();
  out.eval = in.eval();
  out.lambda = in.lambda();
  out.expected_return = in.expected_return();
  out.max_episode_length = in.max_episode_length();
  CopyString(in.prior_version(), out.prior_version);
  out.obs = View<dds_sequence_float>(in.obs());
  out.action = View<dds_sequence_float>(in.action());
  out.task_reward = View<dds_sequence_float>(in.task_reward());
  out.stab_reward = View<dds_sequence_float>(in.stab_reward());
  out.reward = View<dds_sequence_float>(in.reward());
  out.similar_joints = View<dds_sequence_octet>(in.similar_joints());
}

void ToC(const msg::PolicyWeights& in, flam_msg_PolicyWeights& out, ViewScratch&) {
  out.learner_id = in.learner_id();
  ToC(in.header(), out.header);
  out.learner_updates = in.learner_updates();
  out.learner_env_steps = in.learner_env_steps();
  out.act_randomly = in.act_randomly();
  out.model_spec = const_cast<char*>(in.model_spec().c_str());
  out.tensor_numel = View<dds_sequence_unsigned_long>(in.tensor_numel());
  out.data = View<dds_sequence_float>(in.data());
}

void ToC(const msg::ProcessStatus& in, flam_msg_ProcessStatus& out, ViewScratch& scratch) {
  CopyString(in.role(), out.role);
  out.process_id = in.process_id();
  ToC(in.header(), out.header);
  CopyString(in.host(), out.host);
  out.pid = in.pid();
  CopyString(in.state(), out.state);
  out.weights_version = in.weights_version();
  scratch.metrics.resize(in.metrics().size());
  for (size_t i = 0; i < in.metrics().size(); ++i) {
    CopyString(in.metrics()[i].name(), scratch.metrics[i].name);
    scratch.metrics[i].value = in.metrics()[i].value();
  }
  out.metrics = View<dds_sequence_flam_msg_Metric>(scratch.metrics);
  out.recent_returns = View<dds_sequence_float>(in.recent_returns());
}

template <class T>
std::optional<std::string> FromCdr(std::span<const char> cdr, T& out) {
  // Fast CDR reads a buffer it does not own through a non-const pointer but does not write it.
  eprosima::fastcdr::FastBuffer buffer(const_cast<char*>(cdr.data()), cdr.size());
  eprosima::fastcdr::Cdr in(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN,
                            eprosima::fastcdr::Cdr::DDS_CDR);
  try {
    in.read_encapsulation();
    out.deserialize(in);
  } catch (const eprosima::fastcdr::exception::Exception& e) {
    return fmt::format("a serialized sample of {} bytes does not deserialize: {}", cdr.size(),
                       e.what());
  }
  return std::nullopt;
}

template std::optional<std::string> FromCdr(std::span<const char>, msg::TrajectorySegment&);
template std::optional<std::string> FromCdr(std::span<const char>, msg::LabelledSegment&);
template std::optional<std::string> FromCdr(std::span<const char>, msg::PolicyWeights&);
template std::optional<std::string> FromCdr(std::span<const char>, msg::ProcessStatus&);

}  // namespace flam::transport::cyclone
