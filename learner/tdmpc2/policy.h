// Acting with exported TD-MPC2 weights: the plain-C++ facade an actor links to (no torch headers).
//
// An export is what the PolicyWeights sample carries (idl/flam.idl): `model_spec` (JSON with the
// model dims, the planner settings and the name and shape of every tensor), `tensor_numel` and
// `data` (all tensors concatenated, row-major, in the spec's order: encoder, dynamics, reward,
// termination when episodic, pi, Q heads). Target Qs and optimiser state are not part of it.
//
// Implemented in policy.cc (ActingPolicy, the export and import; torch inside) and model_spec.cc
// (the spec's JSON).
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "learner/tdmpc2/config.h"

namespace flam::learner {

struct ExportedPolicy {
  std::string model_spec;
  std::vector<uint32_t> tensor_numel;
  std::vector<float> data;
};

// The parsed model_spec.
struct ModelSpec {
  ModelDims dims;
  PlannerSettings planner;
  std::vector<std::string> tensor_names;
  std::vector<std::vector<int64_t>> tensor_shapes;
};

std::string ModelSpecToJson(const ModelSpec& spec);
// Throws std::invalid_argument naming the missing or malformed field.
ModelSpec ParseModelSpec(const std::string& json);

class WorldModel;  // learner/tdmpc2/world_model.h (torch)

// Export of the acting networks + spec (what PolicyWeights carries), and its checked import.
ExportedPolicy ExportWorldModel(const WorldModel& m, const PlannerSettings& planner);
// Copies the weights of `weights` into `m`; throws std::invalid_argument naming the first tensor
// whose name or shape differs, or a size mismatch, leaving `m` unchanged.
void ImportWorldModel(const ExportedPolicy& weights, WorldModel& m);

// An acting-only model (CPU): load exported weights, then plan (MPPI) or act with the prior.
// Not thread-safe; one per acting thread (it keeps the planner's warm start and its RNG).
class ActingPolicy {
 public:
  // Throws std::invalid_argument when the export is malformed or its tensors do not match the
  // shapes its dims imply.
  ActingPolicy(const ExportedPolicy& weights, uint64_t seed);
  ~ActingPolicy();
  ActingPolicy(const ActingPolicy&) = delete;
  ActingPolicy& operator=(const ActingPolicy&) = delete;

  int obs_dim() const;
  int action_dim() const;
  const ModelDims& dims() const;
  const PlannerSettings& planner() const;

  // Replaces the weights with a newer export of the same dims; the old weights stay on error.
  void LoadWeights(const ExportedPolicy& weights);

  // MPPI when the spec's planner says mpc, else the prior. t0: first step of an episode (no warm
  // start). Throws std::invalid_argument for a wrong obs or action size.
  void Act(std::span<const float> obs, bool t0, bool eval_mode, std::span<float> action);
  void Plan(std::span<const float> obs, bool t0, bool eval_mode, std::span<float> action);
  void ActWithPrior(std::span<const float> obs, bool eval_mode, std::span<float> action);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace flam::learner
