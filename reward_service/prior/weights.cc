#include "reward_service/prior/weights.h"

#include <map>

namespace flam::reward_service {

std::vector<NamedTensor> SaveWeights(const torch::nn::Module& module) {
  std::vector<NamedTensor> out;
  for (const auto& item : module.named_parameters()) {
    NamedTensor t;
    t.name = item.key();
    auto v = item.value().detach().contiguous().to(torch::kFloat32);
    t.shape.assign(v.sizes().begin(), v.sizes().end());
    t.data.assign(v.data_ptr<float>(), v.data_ptr<float>() + v.numel());
    out.push_back(std::move(t));
  }
  return out;
}

void LoadWeights(torch::nn::Module& module, const std::vector<NamedTensor>& tensors,
                 const std::string& model_name) {
  std::map<std::string, const NamedTensor*> by_name;
  for (const auto& t : tensors) by_name[t.name] = &t;
  torch::NoGradGuard no_grad;
  auto params = module.named_parameters();
  if (params.size() != tensors.size()) {
    throw ModelFileError("motion prior '" + model_name + "' has " + std::to_string(tensors.size()) +
                         " tensors; the network it describes has " + std::to_string(params.size()));
  }
  for (auto& item : params) {
    auto it = by_name.find(item.key());
    if (it == by_name.end()) {
      throw ModelFileError("motion prior '" + model_name + "' lacks tensor '" + item.key() + "'");
    }
    const auto& t = *it->second;
    if (std::vector<int64_t>(item.value().sizes().begin(), item.value().sizes().end()) != t.shape) {
      throw ModelFileError("motion prior '" + model_name + "': tensor '" + item.key() +
                           "' has shape " + c10::str(t.shape) + ", the network needs " +
                           c10::str(item.value().sizes()));
    }
    item.value().copy_(torch::from_blob(const_cast<float*>(t.data.data()), item.value().sizes()));
  }
}

}  // namespace flam::reward_service
