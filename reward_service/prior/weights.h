// Moving a module's parameters to and from the model file's named tensors.
#pragma once

#include <torch/torch.h>

#include <string>
#include <vector>

#include "reward_service/prior/model_file.h"

namespace flam::reward_service {

std::vector<NamedTensor> SaveWeights(const torch::nn::Module& module);
// Strict: every parameter must be present with its shape, and no extra tensors. Throws
// ModelFileError naming the first mismatch.
void LoadWeights(torch::nn::Module& module, const std::vector<NamedTensor>& tensors,
                 const std::string& model_name);

}  // namespace flam::reward_service
