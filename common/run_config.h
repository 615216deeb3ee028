// The `run` section of the shared run file: what every process of a run agrees on.
#pragma once

#include <cstdint>
#include <string>

#include "common/config.h"

namespace flam::common {

struct RunSection {
  std::string task = "h1-stand-v0";  // the run's task id (actors/sim/registry.h)
  uint64_t seed = 1;                 // run seed: every random stream derives from it
  // l_s: transitions per segment (DESIGN.md). Actors cut segments of this length (the last of an
  // episode is shorter); every reader rejects a longer one (idl/transport/validation.h).
  int segment_steps = 145;
  // The run's one learner: PolicyWeights.learner_id and its status id. Actors apply weights only
  // from this id.
  uint32_t learner_id = 0;

  template <class V>
  void Visit(V& v) {
    v.Field("task", task, "task id every actor runs and the learner trains on");
    v.Field("seed", seed, "run seed (env seeds, action noise, network init derive from it)");
    // 1000 = msg::kMaxSegmentSteps, one whole episode (idl/messages.h).
    v.Field("segment_steps", segment_steps,
            "l_s: transitions per segment; actors cut them, readers reject longer ones",
            Range<int>{1, 1000});
    v.Field("learner_id", learner_id,
            "the run's learner (PolicyWeights.learner_id); actors apply weights from it only");
  }
};

// The top-level sections of a run file. A process Visit()s its own and Ignore()s the others.
inline constexpr const char* kRunFileSections[] = {"run",    "transport", "actor",
                                                   "reward", "learner",   "launch"};

}  // namespace flam::common
