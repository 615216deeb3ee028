// The `run` section of the shared run file: what every process of a run agrees on.
#pragma once

#include <algorithm>
#include <cstdint>
#include <initializer_list>
#include <iterator>
#include <stdexcept>
#include <string>
#include <string_view>

#include "common/config.h"
#include "common/id_set.h"

namespace flam::common {

struct RunSection {
  std::string task = "h1-stand-v0";  // the run's task id (tasks/catalogue.h)
  uint64_t seed = 1;                 // run seed: every random stream derives from it
  // l_s: transitions per segment (docs/architecture.md §2). Actors cut segments of this length (the
  // last of an episode is shorter); every reader rejects a longer one (transport/validation.h).
  int segment_steps = 145;
  // The run's one learner: PolicyWeights.learner_id and its status id. Actors apply weights only
  // from this id.
  uint32_t learner_id = 0;
  // The actor ids this run admits (an id list, common/id_set.h): the reward services and the
  // learner count segments of any other id as foreign_writer and drop them, an actor with another
  // id refuses to start. The default covers deploy/flam's training actors (ids from
  // --actor-id-base up) and its final-evaluation actor (100000 + the base). Ids are not
  // authenticated: this keeps strays and other runs' actors out, not a participant that copies an
  // admitted id (docs/reliability.md).
  std::string actor_ids = "0-255,100000-100255";

  IdSet AdmittedActors() const { return IdSet::Parse(actor_ids); }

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
    v.Field("actor_ids", actor_ids,
            "actor ids the run admits; segments of other ids are dropped (foreign_writer)",
            Check<std::string>{&CheckIdSet, "id list: 'A-B,C,...'"});
  }

  static void CheckIdSet(std::string_view key, const std::string& value) {
    try {
      IdSet::Parse(value);
    } catch (const std::invalid_argument& e) {
      throw ConfigError("config key '" + std::string(key) + "': " + e.what());
    }
  }
};

// The top-level sections of a run file. A process Visit()s its own and Ignore()s the others.
inline constexpr std::string_view kRunFileSections[] = {"run",    "transport", "actor",
                                                        "reward", "learner",   "launch"};

// Ignore()s every run-file section not in `own` (the ones the caller Visit()s), so that a run file
// written for every process loads in each, and an override of another process's section is
// accepted and does nothing. Throws std::logic_error for a name that is not a section.
template <class V>
void IgnoreOtherSections(V& v, std::initializer_list<std::string_view> own) {
  for (std::string_view s : own) {
    if (std::find(std::begin(kRunFileSections), std::end(kRunFileSections), s) ==
        std::end(kRunFileSections)) {
      throw std::logic_error("'" + std::string(s) + "' is not a run-file section");
    }
  }
  for (std::string_view s : kRunFileSections) {
    if (std::find(own.begin(), own.end(), s) == own.end()) v.Ignore(s);
  }
}

}  // namespace flam::common
