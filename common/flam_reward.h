// FLAM's training reward, paper Eq. 7: R = R_T + lambda * q / l_e * R_S. The one definition every
// process uses: the reward service when it labels a segment, the learner when it re-weights
// labelled segments (--lambda), flam-train-local when it labels an episode. docs/reward.md.
#pragma once

#include "common/config.h"

namespace flam::common {

// l_e of Eq. 7: the maximum episode length, 1000 for every task (paper Table I; the official code
// passes 1000 for all tasks, also for the 500-step push and basketball).
inline constexpr double kEq7EpisodeLength = 1000;

// Eq. 7 for one transition: task reward r_t, stabilizing reward r_s of the state it reached.
inline double FlamReward(double r_t, double r_s, double lambda, double q,
                         double l_e = kEq7EpisodeLength) {
  return r_t + lambda * q / l_e * r_s;
}

// The `learner.lambda` key of flam-learner and flam-train-local, one definition for both: < 0 (the
// default) trains on Eq. 7 with the task's lambda from the task catalogue (tasks/catalogue.h; a
// task without a stabilizing reward, such as cart-pole, then trains on R_T alone), 0 plain
// TD-MPC2, > 0 Eq. 7 with this lambda.
inline constexpr double kTaskLambda = -1;
template <class V>
void VisitLambda(V& v, double& lambda) {
  v.Field("lambda", lambda,
          "Eq. 7 lambda: < 0 the task's (tasks/catalogue.cc: 1, or 0.5 for crawl and the sit "
          "tasks; 0 for a task without a stabilizing reward), 0 plain TD-MPC2, > 0 this value",
          Range<double>{-1, 100});
}

}  // namespace flam::common
