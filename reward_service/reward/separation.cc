#include "reward_service/reward/separation.h"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "common/seed.h"
#include "reward_service/prior/dataset.h"

namespace flam::reward_service {

double Auroc(const std::vector<float>& pos, const std::vector<float>& neg) {
  if (pos.empty() || neg.empty()) return 0.5;
  std::vector<float> n = neg;
  std::sort(n.begin(), n.end());
  double wins = 0;
  for (float p : pos) {
    const auto lo = std::lower_bound(n.begin(), n.end(), p);
    const auto hi = std::upper_bound(n.begin(), n.end(), p);
    wins += static_cast<double>(lo - n.begin()) + 0.5 * static_cast<double>(hi - lo);
  }
  return wins / (static_cast<double>(pos.size()) * static_cast<double>(n.size()));
}

namespace {

constexpr int kConditions = 5;  // clean, the three test corruptions, the training mix
constexpr int kTrainingMix = 4;

// Frame scores of one group, per condition.
struct Scores {
  std::array<std::vector<float>, kConditions> f_s;
  std::array<int64_t, kConditions> rewarded{};
  SeparationGroup Summarise() const {
    SeparationGroup g;
    const auto& clean = f_s[0];
    g.frames = static_cast<int64_t>(clean.size());
    if (g.frames == 0) return g;
    auto share = [](int64_t k, size_t n) {
      return n ? static_cast<double>(k) / static_cast<double>(n) : 0.0;
    };
    g.clean_rewarded = share(rewarded[0], clean.size());
    double sum = 0;
    for (float v : clean) sum += v;
    g.clean_mean_f_s = sum / static_cast<double>(clean.size());
    std::vector<float> all;
    for (int k = 0; k < 3; ++k) {
      g.corrupted_rewarded[k] = share(rewarded[k + 1], f_s[k + 1].size());
      g.auroc[k] = Auroc(clean, f_s[k + 1]);
      all.insert(all.end(), f_s[k + 1].begin(), f_s[k + 1].end());
    }
    g.auroc_all = Auroc(clean, all);
    g.training_mix_rewarded = share(rewarded[kTrainingMix], f_s[kTrainingMix].size());
    g.auroc_training_mix = Auroc(clean, f_s[kTrainingMix]);
    return g;
  }
  void Append(int condition, const std::vector<FrameScore>& s) {
    for (const auto& x : s) {
      f_s[static_cast<size_t>(condition)].push_back(x.f_s);
      rewarded[static_cast<size_t>(condition)] += x.r_s > 0;
    }
  }
};

nlohmann::json GroupJson(const SeparationGroup& g) {
  nlohmann::json j;
  j["frames_per_condition"] = g.frames;
  j["clean"] = {{"rewarded_fraction", g.clean_rewarded}, {"mean_f_s", g.clean_mean_f_s}};
  for (int k = 0; k < 3; ++k) {
    j[std::string(TestCorruptionName(kTestCorruptions[k]))] = {
        {"rewarded_fraction", g.corrupted_rewarded[k]}, {"auroc", g.auroc[k]}};
  }
  j["auroc_all"] = g.auroc_all;
  j["training_mix"] = {{"rewarded_fraction", g.training_mix_rewarded},
                       {"auroc", g.auroc_training_mix}};
  return j;
}

}  // namespace

SeparationResult EvaluateSeparation(WindowScorer& scorer, const std::vector<Clip>& clips,
                                    int windows, uint64_t seed,
                                    const CorruptionConfig& training_mix) {
  const Skeleton& sk = scorer.prior().skeleton();
  const int frames = scorer.prior().frames();
  CorruptionConfig unstable = training_mix;
  unstable.p_clean = 0;
  unstable.w_small_noise = 0;
  std::map<std::string, std::vector<Clip>> by_type;
  for (const auto& c : clips) by_type[c.motion_type.empty() ? "other" : c.motion_type].push_back(c);

  std::map<std::string, Scores> scores;
  Scores pooled;
  std::mt19937_64 rng(seed);
  uint64_t window_id = 0;
  for (const auto& [type, group] : by_type) {
    std::vector<std::vector<BodyState>> batch;
    std::vector<uint64_t> seeds;
    std::vector<int> condition;
    WindowPoses wp;
    for (int w = 0; w < windows; ++w, ++window_id) {
      SampleWindow(group, frames, 0.0, rng, wp);
      for (int k = 0; k < kConditions; ++k) {
        std::vector<BodyPose> poses(wp.clean.begin(), wp.clean.begin() + wp.valid);
        if (k >= 1 && k <= 3) CorruptForTest(poses, wp.valid, kTestCorruptions[k - 1], rng);
        if (k == kTrainingMix) CorruptForTraining(poses, wp.valid, unstable, rng);
        std::vector<BodyState> states(poses.size());
        for (size_t f = 0; f < poses.size(); ++f) sk.ForwardKinematics(poses[f], states[f]);
        batch.push_back(std::move(states));
        seeds.push_back(common::DeriveSeed(seed, {window_id, 7}));
        condition.push_back(k);
      }
    }
    std::vector<std::vector<FrameScore>> out;
    constexpr size_t kChunk = 32;
    for (size_t at = 0; at < batch.size(); at += kChunk) {
      const size_t n = std::min(kChunk, batch.size() - at);
      std::vector<std::vector<BodyState>> part(batch.begin() + static_cast<long>(at),
                                               batch.begin() + static_cast<long>(at + n));
      scorer.Score(part, std::span<const uint64_t>(&seeds[at], n), out);
      for (size_t i = 0; i < n; ++i) {
        scores[type].Append(condition[at + i], out[i]);
        pooled.Append(condition[at + i], out[i]);
      }
    }
  }
  SeparationResult r;
  r.pooled = pooled.Summarise();
  for (const auto& [type, s] : scores) r.by_type[type] = s.Summarise();
  return r;
}

std::string SeparationResult::ToJson() const {
  nlohmann::json j = GroupJson(pooled);
  for (const auto& [type, g] : by_type) j["by_type"][type] = GroupJson(g);
  return j.dump();
}

}  // namespace flam::reward_service
