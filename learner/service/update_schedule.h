// When the learner may update: the reference's schedule (docs/tdmpc2.md §5, online_trainer.py)
// carried over to a stream of ingested env steps. No update while the first seed_steps env steps
// (random actions) arrive; once they are in, a burst of seed_steps updates; after that
// update_ratio updates per ingested env step (the paper's step d: 1). A learner that has done
// Allowed(ingested) updates waits for data instead of overtraining.
#pragma once

#include <cstdint>

namespace flam::learner {

class UpdateSchedule {
 public:
  // Throws std::invalid_argument for seed_steps < 1 or ratio <= 0.
  UpdateSchedule(int64_t seed_steps, double ratio);

  int64_t seed_steps() const { return seed_steps_; }
  double ratio() const { return ratio_; }

  // Updates allowed in total once `ingested` env steps are in the buffer:
  // 0 below seed_steps, then seed_steps + floor(ratio * (ingested - seed_steps)).
  int64_t Allowed(int64_t ingested) const;
  // Updates allowed but not done yet (never negative).
  int64_t Owed(int64_t ingested, int64_t updates) const;
  // Actors act randomly until the seed burst is done (the reference acts with the agent from the
  // step after its burst).
  bool ActRandomly(int64_t updates) const { return updates < seed_steps_; }

 private:
  int64_t seed_steps_;
  double ratio_;
};

// The reference's seed_steps: max(1000, 5 * episode length) (online_trainer / envs), or
// `configured` when it is > 0.
int64_t SeedSteps(int64_t configured, int episode_length);

}  // namespace flam::learner
