#include "bench/learner/learner_bench.h"

#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <iostream>
#include <random>
#include <vector>

#include "common/statistics.h"
#include "learner/tdmpc2/agent.h"
#include "learner/tdmpc2/runtime.h"

namespace flam::bench {
namespace {

using learner::Agent;
using learner::Batch;
using learner::ConfigureRuntime;
using learner::ModelDims;
using learner::PlannerSettings;
using learner::RuntimeInfo;
using learner::TdMpc2Config;

// One GEMM: (m x k) times (k x n).
struct Gemm {
  int64_t m, k, n;
};

// The GEMMs of one Linear layer `rows x in -> out`: forward, and with `dx` / `dw` the backward
// products dX = dY W and dW = dY^T X.
void AddLinear(std::vector<Gemm>& g, int64_t rows, int64_t in, int64_t out, bool dx, bool dw) {
  g.push_back({rows, in, out});
  if (dx) g.push_back({rows, out, in});
  if (dw) g.push_back({out, rows, in});
}

struct Shapes {
  int64_t obs, act, latent, enc, mlp, bins = 101, num_q;
  int64_t batch, horizon, samples, pi_trajs, iterations;
  bool q_subset, share_first_layer, encode_once;
};

// Every Linear of one update (docs/tdmpc2.md §4) with the grads autograd needs: no dX into obs or
// into the detached latents of the policy step; no dW for the detached and target Qs.
std::vector<Gemm> UpdateGemms(const Shapes& s) {
  std::vector<Gemm> g;
  const int64_t b = s.batch, h = s.horizon, za = s.latent + s.act;
  auto head = [&](int64_t rows, int64_t out, bool dx, bool dw) {
    AddLinear(g, rows, za, s.mlp, dx, dw);
    AddLinear(g, rows, s.mlp, s.mlp, dx, dw);
    AddLinear(g, rows, s.mlp, out, dx, dw);
  };
  auto pi = [&](int64_t rows, bool first_dx, bool dx, bool dw) {
    AddLinear(g, rows, s.latent, s.mlp, first_dx, dw);
    AddLinear(g, rows, s.mlp, s.mlp, dx, dw);
    AddLinear(g, rows, s.mlp, 2 * s.act, dx, dw);
  };
  const int64_t picked = s.q_subset ? 2 : s.num_q;
  // Encoder: obs[1..H] without grad and obs[0] with, or all H+1 rows in one pass with grad.
  if (s.encode_once) {
    AddLinear(g, (h + 1) * b, s.obs, s.enc, false, true);
    AddLinear(g, (h + 1) * b, s.enc, s.latent, true, true);
  } else {
    AddLinear(g, h * b, s.obs, s.enc, false, false);
    AddLinear(g, h * b, s.enc, s.latent, false, false);
    AddLinear(g, b, s.obs, s.enc, false, true);
    AddLinear(g, b, s.enc, s.latent, true, true);
  }
  // TD target: pi and the target heads on the next latents.
  pi(h * b, false, false, false);
  for (int64_t k = 0; k < picked; ++k) head(h * b, s.bins, false, false);
  // Rollout through H dynamics steps.
  for (int64_t t = 0; t < h; ++t) head(b, s.latent, true, true);
  // Reward and every Q head on (z_0..z_{H-1}, a).
  head(h * b, s.bins, true, true);
  for (int64_t k = 0; k < s.num_q; ++k) head(h * b, s.bins, true, true);
  // Policy step on the H+1 detached latents, through two detached heads (more are only evaluated).
  pi((h + 1) * b, false, true, true);
  for (int64_t k = 0; k < picked; ++k) head((h + 1) * b, s.bins, k < 2, false);
  return g;
}

std::vector<Gemm> PlanGemms(const Shapes& s) {
  std::vector<Gemm> g;
  const int64_t n = s.samples, p = s.pi_trajs, za = s.latent + s.act;
  auto head = [&](int64_t rows, int64_t out, bool shared_z) {
    if (shared_z) {
      AddLinear(g, rows, s.act, s.mlp, false, false);  // W_a a; W_z z is done once per plan
    } else {
      AddLinear(g, rows, za, s.mlp, false, false);
    }
    AddLinear(g, rows, s.mlp, s.mlp, false, false);
    AddLinear(g, rows, s.mlp, out, false, false);
  };
  auto pi = [&](int64_t rows) {
    AddLinear(g, rows, s.latent, s.mlp, false, false);
    AddLinear(g, rows, s.mlp, s.mlp, false, false);
    AddLinear(g, rows, s.mlp, 2 * s.act, false, false);
  };
  AddLinear(g, 1, s.obs, s.enc, false, false);
  AddLinear(g, 1, s.enc, s.latent, false, false);
  if (s.share_first_layer) {
    AddLinear(g, 1, s.latent, s.mlp, false, false);  // reward W_z z
    AddLinear(g, 1, s.latent, s.mlp, false, false);  // dynamics W_z z
  }
  for (int64_t t = 0; t < s.horizon; ++t) {
    pi(t == 0 && s.share_first_layer ? 1 : p);
    if (t + 1 < s.horizon) head(p, s.latent, t == 0 && s.share_first_layer);
  }
  const int64_t picked = s.q_subset ? 2 : s.num_q;
  for (int64_t it = 0; it < s.iterations; ++it) {
    for (int64_t t = 0; t < s.horizon; ++t) {
      head(n, s.bins, t == 0 && s.share_first_layer);
      head(n, s.latent, t == 0 && s.share_first_layer);
    }
    pi(n);
    for (int64_t k = 0; k < picked; ++k) head(n, s.bins, false);
  }
  return g;
}

double Gflop(const std::vector<Gemm>& g) {
  double f = 0;
  for (const auto& x : g) f += 2.0 * x.m * x.k * x.n;
  return f / 1e9;
}

using Clock = std::chrono::steady_clock;

double ProcessCpuMs() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
}

// Median wall time and median process CPU time (all threads, OpenMP spinning included) per call.
// On a busy machine the wall time of a 1-thread run is inflated; its CPU time is not.
struct Timing {
  double wall_ms = 0;
  double cpu_ms = 0;
};

template <class F>
Timing Median(int warmup, int repeats, F&& f) {
  for (int i = 0; i < warmup; ++i) f();
  std::vector<double> wall, cpu;
  for (int i = 0; i < repeats; ++i) {
    const auto t0 = Clock::now();
    const double c0 = ProcessCpuMs();
    f();
    cpu.push_back(ProcessCpuMs() - c0);
    wall.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  return {flam::common::Median(std::move(wall)), flam::common::Median(std::move(cpu))};
}

// The same products with at::mm_out on preallocated random operands.
Timing Raw(const std::vector<Gemm>& gemms, int warmup, int repeats) {
  std::vector<std::array<torch::Tensor, 3>> ops;
  for (const auto& g : gemms) {
    ops.push_back({torch::randn({g.m, g.k}), torch::randn({g.k, g.n}), torch::empty({g.m, g.n})});
  }
  return Median(warmup, repeats, [&] {
    for (auto& [a, b, c] : ops) at::mm_out(c, a, b);
  });
}

Batch RandomBatch(int h, int b, int o, int a) {
  std::mt19937_64 rng(1);
  std::normal_distribution<float> normal;
  Batch batch;
  batch.Resize(h, b, o, a);
  for (auto& x : batch.obs) x = normal(rng);
  for (auto& x : batch.action) x = std::tanh(normal(rng));
  for (auto& x : batch.reward) x = normal(rng);
  return batch;
}

}  // namespace

nlohmann::json MeasureLearner(const LearnerBenchOptions& o) {
  nlohmann::json out = {{"benchmark", "flam-bench-learner"},
                        {"model_size", o.model_size},
                        {"batch_size", 256},
                        {"horizon", 3},
                        {"rows", nlohmann::json::array()}};
  struct Variant {
    const char* name;
    bool q_subset, share_first_layer, encode_once;
  };
  // "default": the savings that are on by default (encode_once is off: measured slower).
  std::vector<Variant> variants = {{"default", true, true, false}};
  if (o.compare_savings) variants.push_back({"none", false, false, false});
  if (o.ablate_savings) {
    variants.push_back({"no_eval_sampled_q_only", false, true, false});
    variants.push_back({"no_share_first_layer", true, false, false});
    variants.push_back({"with_encode_once", true, true, true});
  }
  for (const std::string& robot : o.robots) {
    const int obs_dim = robot == "h1" ? 51 : 151;
    const int a = robot == "h1" ? 19 : 61;
    for (int th : o.threads) {
      const RuntimeInfo rt = ConfigureRuntime(th, 0);
      for (const Variant& v : variants) {
        TdMpc2Config cfg;
        cfg.model_size = o.model_size;
        cfg.eval_sampled_q_only = v.q_subset;
        cfg.share_first_layer = v.share_first_layer;
        cfg.encode_once = v.encode_once;
        Agent agent(cfg, {obs_dim, a, 1000}, 1);
        const ModelDims& d = agent.dims();
        const PlannerSettings& p = agent.planner();
        const Shapes s{obs_dim,        a,
                       d.latent_dim,   d.enc_dim,
                       d.mlp_dim,      101,
                       d.num_q,        cfg.batch_size,
                       cfg.horizon,    p.num_samples,
                       p.num_pi_trajs, p.iterations,
                       v.q_subset,     v.share_first_layer,
                       v.encode_once};
        const Batch batch = RandomBatch(cfg.horizon, cfg.batch_size, obs_dim, a);
        std::vector<float> obs(obs_dim, 0.1f), action(a);
        if (!o.only.empty()) {
          int i = 0;
          const Timing t = Median(o.warmup, o.repeats, [&] {
            if (o.only == "update") agent.Update(batch);
            if (o.only == "plan") agent.Act(obs, i++ == 0, false, action);
          });
          std::cerr << robot << " threads " << th << " savings " << v.name << ": " << o.only << " "
                    << t.wall_ms << " ms (cpu " << t.cpu_ms << ")\n";
          continue;
        }
        const Timing update = Median(o.warmup, o.repeats, [&] { agent.Update(batch); });
        bool t0 = true;
        const Timing plan = Median(o.warmup, o.repeats, [&] {
          agent.Act(obs, t0, false, action);
          t0 = false;
        });
        const auto ug = UpdateGemms(s);
        const auto pg = PlanGemms(s);
        const Timing raw_update = Raw(ug, o.warmup, o.repeats);
        const Timing raw_plan = Raw(pg, o.warmup, o.repeats);
        // docs/tdmpc2.md §8 (h1hand, official code: all 5 heads): 39.0 GFLOP per
        // update, 48.7 per 6-iteration plan (64.9 with 8). For h1 the same count from the
        // official code's shapes (our enumeration with the savings off).
        Shapes official = s;
        official.q_subset = official.share_first_layer = official.encode_once = false;
        const double ref_update = robot == "h1hand" ? 39.0 : Gflop(UpdateGemms(official));
        const double ref_plan =
            robot == "h1hand" ? (p.iterations == 8 ? 64.9 : 48.7) : Gflop(PlanGemms(official));
        out["rows"].push_back({
            {"robot", robot},
            {"obs_dim", obs_dim},
            {"action_dim", a},
            {"threads", rt.torch_threads},
            {"blas", rt.blas},
            {"blas_threads", rt.blas_threads},
            {"savings", v.name},
            {"parameters", agent.num_parameters()},
            {"plan_iterations", p.iterations},
            {"update_ms", update.wall_ms},
            {"update_cpu_ms", update.cpu_ms},
            {"update_raw_gemm_ms", raw_update.wall_ms},
            {"update_raw_gemm_cpu_ms", raw_update.cpu_ms},
            {"update_overhead", update.wall_ms / raw_update.wall_ms},
            {"update_overhead_cpu", update.cpu_ms / raw_update.cpu_ms},
            {"update_gflop_executed", Gflop(ug)},
            {"update_gflop_reference", ref_update},
            {"update_reference_gflop_per_s", ref_update / (update.wall_ms / 1000)},
            {"plan_ms", plan.wall_ms},
            {"plan_cpu_ms", plan.cpu_ms},
            {"plan_raw_gemm_ms", raw_plan.wall_ms},
            {"plan_raw_gemm_cpu_ms", raw_plan.cpu_ms},
            {"plan_overhead", plan.wall_ms / raw_plan.wall_ms},
            {"plan_overhead_cpu", plan.cpu_ms / raw_plan.cpu_ms},
            {"plan_gflop_executed", Gflop(pg)},
            {"plan_gflop_reference", ref_plan},
            {"plan_reference_gflop_per_s", ref_plan / (plan.wall_ms / 1000)},
        });
        std::cerr << robot << " threads " << th << " savings " << v.name << ": update "
                  << update.wall_ms << " ms (cpu " << update.cpu_ms << ", raw "
                  << raw_update.wall_ms << " / cpu " << raw_update.cpu_ms << "), plan "
                  << plan.wall_ms << " ms (cpu " << plan.cpu_ms << ", raw " << raw_plan.wall_ms
                  << " / cpu " << raw_plan.cpu_ms << ")\n";
      }
    }
  }
  double load[3] = {0, 0, 0};
  if (getloadavg(load, 3) == 3) out["load_average_1_5_15"] = {load[0], load[1], load[2]};
  const char* wait = std::getenv("OMP_WAIT_POLICY");
  out["omp_wait_policy"] = wait ? wait : "(unset: active)";
  return out;
}

}  // namespace flam::bench
