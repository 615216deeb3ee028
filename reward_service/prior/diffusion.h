// Cosine noise schedule (Nichol & Dhariwal 2021, s = 0.008, beta clipped at 0.999, as RoHM's;
// docs/motion_prior.md §2)
// and the DDIM step list used at inference (Song et al. 2021, eta = 0, x0-parameterised).
#pragma once

#include <vector>

namespace flam::reward_service {

// alpha_bar[t] for t = 0 .. steps-1.
std::vector<double> CosineAlphaBar(int steps);

// `count` step indices from steps-1 down to 0, evenly spaced (DDIM's sub-sequence tau).
std::vector<int> DdimTimesteps(int steps, int count);

}  // namespace flam::reward_service
