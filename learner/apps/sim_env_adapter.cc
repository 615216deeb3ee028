#include "learner/apps/sim_env_adapter.h"

#include <algorithm>

namespace flam::learner {

void SimEnvAdapter::Reset(uint64_t seed, std::span<float> obs) {
  const std::span<const float> o = env_->Reset(seed);
  std::copy(o.begin(), o.end(), obs.begin());
}

StepResult SimEnvAdapter::Step(std::span<const float> action, std::span<float> obs) {
  const sim::StepResult& r = env_->Step(action);
  std::copy(r.obs.begin(), r.obs.end(), obs.begin());
  return {r.reward, r.terminated, r.truncated};
}

void SimEnvAdapter::WritePose(std::span<float> pose) const {
  env_->WriteRobotPose(pose.first<msg::kRobotPoseDim>());
}

}  // namespace flam::learner
