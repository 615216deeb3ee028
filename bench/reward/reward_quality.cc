#include "bench/reward/reward_quality.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <numbers>
#include <random>

#include "actors/sim/registry.h"
#include "actors/sim/scripted_motion.h"
#include "common/seed.h"
#include "reward_service/motion/retarget.h"
#include "reward_service/prior/dataset.h"
#include "reward_service/prior/stable_windows.h"
#include "reward_service/reward/segment_labeler.h"
#include "reward_service/reward/separation.h"

namespace flam::bench {

namespace {

constexpr size_t kDim = msg::kRobotPoseDim;
constexpr int kSegmentSteps = 145;  // l_s, paper Table I
constexpr double kRadToDeg = 180 / std::numbers::pi;

// Episodes of robot poses: rows of kDim, one more row than transitions per episode.
struct Rollouts {
  std::vector<std::vector<float>> episodes;
  void Add(std::vector<float> rows) { episodes.push_back(std::move(rows)); }
};

// Per labelled transition: the score and the state it reached.
struct Frame {
  float f_s = 0;
  bool rewarded = false;
  double tilt_deg = 0, pelvis_z = 0;
};

std::vector<Frame> Label(reward_service::SegmentLabeler& labeler, const Rollouts& r,
                         uint64_t seed) {
  std::vector<Frame> frames;
  reward_service::EpisodeLabels labels;
  for (size_t e = 0; e < r.episodes.size(); ++e) {
    const auto& rows = r.episodes[e];
    const size_t steps = rows.size() / kDim - 1;
    const std::vector<float> rt(steps, 0.0f);
    reward_service::LabelEpisode(labeler, rows, {}, rt, reward_service::TaskRewardParams{}, seed, 0,
                                 e, kSegmentSteps, labels);
    for (size_t t = 0; t < steps; ++t) {
      const float* q = &rows[(t + 1) * kDim];
      const reward_service::Mat3 base =
          reward_service::MatFromQuat({q[msg::kPoseBaseQuat], q[msg::kPoseBaseQuat + 1],
                                       q[msg::kPoseBaseQuat + 2], q[msg::kPoseBaseQuat + 3]});
      // The H1's torso turns about the pelvis z axis only: its tilt is the pelvis's.
      frames.push_back({labels.f_s[t], labels.stab_reward[t] > 0,
                        std::acos(std::clamp(base(2, 2), -1.0, 1.0)) * kRadToDeg,
                        q[msg::kPoseBasePos + 2]});
    }
  }
  return frames;
}

double RewardedShare(const std::vector<Frame>& frames) {
  if (frames.empty()) return 0;
  double n = 0;
  for (const auto& f : frames) n += f.rewarded ? 1 : 0;
  return n / static_cast<double>(frames.size());
}

nlohmann::json Summary(const std::vector<Frame>& frames) {
  double f_s = 0;
  for (const auto& f : frames) f_s += f.f_s;
  return {{"frames", frames.size()},
          {"rewarded_fraction", RewardedShare(frames)},
          {"mean_f_s", frames.empty() ? 0.0 : f_s / static_cast<double>(frames.size())}};
}

std::vector<float> Held(const reward_service::RobotPose& q, int steps) {
  std::vector<float> rows;
  for (int r = 0; r <= steps; ++r) rows.insert(rows.end(), q.begin(), q.end());
  return rows;
}

Rollouts Simulate(const std::string& policy, int episodes, int max_steps, uint64_t seed) {
  sim::EnvOptions options;
  options.support = policy == "scripted";
  auto env = sim::MakeEnv("h1-stand-v0", options);
  Rollouts out;
  std::vector<float> action(static_cast<size_t>(env->spec().action_dim), 0.0f);
  std::array<float, kDim> pose{};
  std::array<double, 3> support_pos{};
  std::array<double, 4> support_quat{};
  for (int e = 0; e < episodes; ++e) {
    const uint64_t episode_seed = common::DeriveSeed(seed, {static_cast<uint64_t>(e)});
    env->Reset(episode_seed);
    std::unique_ptr<sim::ScriptedMotion> script;
    if (policy == "scripted") {
      script = std::make_unique<sim::ScriptedMotion>(*env, common::DeriveSeed(episode_seed, {1}));
    }
    sim::Rng rng;
    rng.Seed(common::DeriveSeed(episode_seed, {2}));
    std::vector<float> rows;
    env->WriteRobotPose(pose);
    rows.insert(rows.end(), pose.begin(), pose.end());
    for (int t = 0; t < max_steps; ++t) {
      if (script) {
        script->Act(t, action, support_pos, support_quat);
        env->MoveSupport(support_pos, support_quat);
      } else if (policy == "random") {
        for (auto& a : action) a = static_cast<float>(rng.Uniform(-1, 1));
      }
      const auto& r = env->Step(action);
      env->WriteRobotPose(pose);
      rows.insert(rows.end(), pose.begin(), pose.end());
      if (r.terminated || r.truncated) break;
    }
    out.Add(std::move(rows));
  }
  return out;
}

nlohmann::json HumanHeldout(reward_service::MotionPrior& prior,
                            const reward_service::RewardConfig& config, const QualityOptions& o) {
  const reward_service::CorpusConfig corpus;
  std::vector<reward_service::Clip> clips;
  for (const auto& folder : corpus.folders) {
    const auto dir = std::filesystem::path(o.mocap_dir) / folder;
    if (!std::filesystem::is_directory(dir)) continue;
    std::vector<std::filesystem::path> files;
    for (const auto& f : std::filesystem::directory_iterator(dir)) files.push_back(f.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      if (f.extension() != ".bvh" && f.extension() != ".amc") continue;
      const std::string trial = reward_service::TrialFromFileName(f.stem().string());
      const std::string type = reward_service::HeldoutType(corpus, trial);
      if (type.empty()) continue;
      bool seen = false;
      for (const auto& c : clips) seen |= c.trial == trial;
      if (seen) continue;  // one copy per trial, as the corpus reads them
      reward_service::Clip clip = reward_service::LoadClip(f, prior.skeleton());
      for (auto& fr : clip.frames) reward_service::ProjectToRobotJoints(prior.skeleton(), fr);
      clip.motion_type = type;
      clips.push_back(std::move(clip));
    }
  }
  if (clips.empty()) return nullptr;
  reward_service::WindowScorer scorer(prior, config);
  return nlohmann::json::parse(
      reward_service::EvaluateSeparation(scorer, clips, o.heldout_windows, o.seed).ToJson());
}

}  // namespace

nlohmann::json MeasureRewardQuality(reward_service::MotionPrior& prior,
                                    const reward_service::RewardConfig& config,
                                    const QualityOptions& o) {
  reward_service::SegmentLabeler labeler(prior, config);
  const reward_service::RobotToHuman mapping(prior.skeleton());
  nlohmann::json j;
  j["distance"] = config.distance;
  j["official_quirks"] = config.official_quirks;

  Rollouts keyframe;
  keyframe.Add(Held(reward_service::H1Keyframe(), kSegmentSteps));
  j["keyframe"] = Summary(Label(labeler, keyframe, o.seed));

  Rollouts postures;
  std::mt19937_64 rng(common::DeriveSeed(o.seed, {3}));
  for (int k = 0; k < o.postures; ++k) {
    reward_service::RobotPose q = reward_service::RandomUprightPosture(rng);
    reward_service::PutFeetOnFloor(mapping, q);
    postures.Add(Held(q, kSegmentSteps));
  }
  const auto posture_frames = Label(labeler, postures, o.seed);
  j["postures"] = Summary(posture_frames);
  int rewarded_postures = 0;
  for (size_t k = 0; k < static_cast<size_t>(o.postures); ++k) {
    int n = 0;
    for (int t = 0; t < kSegmentSteps; ++t) n += posture_frames[k * kSegmentSteps + t].rewarded;
    rewarded_postures += n * 2 > kSegmentSteps ? 1 : 0;
  }
  j["postures"]["postures_mostly_rewarded"] = rewarded_postures;
  j["postures"]["postures"] = o.postures;

  const auto stable =
      Label(labeler, Simulate("scripted", o.supported_episodes, o.supported_steps, o.seed), o.seed);
  j["supported"] = Summary(stable);

  std::vector<Frame> falls;
  for (const char* policy : {"zero", "random"}) {
    const auto f = Label(labeler, Simulate(policy, o.falls_per_policy, 1000, o.seed + 1), o.seed);
    j["falls"][policy] = Summary(f);
    falls.insert(falls.end(), f.begin(), f.end());
  }
  // Bins of the falling frames by torso tilt and by pelvis height.
  auto bins = [&](const std::vector<double>& edges, double Frame::*value, const char* key) {
    for (size_t b = 0; b + 1 < edges.size(); ++b) {
      std::vector<Frame> in;
      for (const auto& f : falls) {
        if (f.*value >= edges[b] && f.*value < edges[b + 1]) in.push_back(f);
      }
      j["falls"][key].push_back(
          {{"from", edges[b]}, {"to", edges[b + 1]}, {"summary", Summary(in)}});
    }
  };
  bins({0, 15, 30, 45, 60, 180}, &Frame::tilt_deg, "by_tilt_deg");
  bins({0, 0.3, 0.5, 0.7, 0.9, 10}, &Frame::pelvis_z, "by_pelvis_height_m");
  std::vector<Frame> fallen;
  std::vector<float> fallen_f_s, stable_f_s;
  for (const auto& f : falls) {
    if (f.tilt_deg > 45 || f.pelvis_z < 0.5) {
      fallen.push_back(f);
      fallen_f_s.push_back(f.f_s);
    }
  }
  for (const auto& f : stable) stable_f_s.push_back(f.f_s);
  j["fallen"] = Summary(fallen);
  j["auroc_stable_vs_fallen"] = reward_service::Auroc(stable_f_s, fallen_f_s);

  if (!o.mocap_dir.empty()) j["human_heldout"] = HumanHeldout(prior, config, o);
  return j;
}

std::string CheckRewardQuality(const nlohmann::json& q) {
  std::string failed;
  auto check = [&](bool ok, const std::string& what) {
    if (!ok) failed += (failed.empty() ? "" : "; ") + what;
  };
  const auto share = [&](const char* k) { return q.at(k).at("rewarded_fraction").get<double>(); };
  check(share("keyframe") >= 0.8, "keyframe rewarded < 80%");
  check(share("postures") >= 0.8, "random postures rewarded < 80%");
  check(share("supported") >= 0.8, "supported frames rewarded < 80%");
  check(share("fallen") <= 0.05, "fallen frames rewarded > 5%");
  check(q.at("auroc_stable_vs_fallen").get<double>() >= 0.9, "AUROC stable vs fallen < 0.9");
  if (q.contains("human_heldout") && !q["human_heldout"].is_null()) {
    const auto& h = q["human_heldout"];
    auto human = [&](const nlohmann::json& g, const std::string& name) {
      check(g.at("clean").at("rewarded_fraction").get<double>() >= 0.95,
            name + ": clean frames rewarded < 95%");
      check(g.at("auroc_all").get<double>() >= 0.97, name + ": AUROC < 0.97");
    };
    human(h, "human pooled");
    for (const auto& [type, g] : h.at("by_type").items()) human(g, "human " + type);
  }
  return failed;
}

}  // namespace flam::bench
