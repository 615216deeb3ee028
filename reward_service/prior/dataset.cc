#include "reward_service/prior/dataset.h"

#include <algorithm>
#include <stdexcept>

#include "common/log.h"
#include "reward_service/mapping/robot_to_human.h"
#include "reward_service/motion/representation.h"
#include "reward_service/motion/retarget.h"

namespace flam::reward_service {

namespace {
bool Contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}
}  // namespace

std::string HeldoutType(const CorpusConfig& c, const std::string& trial) {
  const std::pair<const char*, const std::vector<std::string>*> types[] = {
      {"walk", &c.heldout_walk},
      {"run", &c.heldout_run},
      {"sit", &c.heldout_sit},
      {"reach", &c.heldout_reach},
      {"other", &c.heldout_other}};
  for (const auto& [name, trials] : types) {
    if (Contains(*trials, trial)) return name;
  }
  return "";
}

Corpus LoadCorpus(const std::filesystem::path& dir, const CorpusConfig& config,
                  const Skeleton& skeleton) {
  Corpus corpus;
  std::vector<std::string> seen_trials;
  for (const auto& folder : config.folders) {
    const auto path = dir / folder;
    if (!std::filesystem::is_directory(path)) {
      throw std::runtime_error("mocap folder '" + path.string() + "' does not exist");
    }
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(path)) {
      const auto ext = e.path().extension();
      if (ext == ".bvh" || ext == ".amc") files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    for (const auto& file : files) {
      const std::string trial = TrialFromFileName(file.stem().string());
      if (Contains(config.exclude_trials, trial)) continue;
      if (config.one_copy_per_trial && !trial.empty() && Contains(seen_trials, trial)) {
        corpus.duplicates.push_back(file.string());
        continue;
      }
      Clip clip;
      try {
        clip = LoadClip(file, skeleton);
      } catch (const std::exception& e) {
        corpus.skipped.push_back(file.string() + ": " + e.what());
        continue;
      }
      if (static_cast<double>(clip.frames.size()) / clip.fps < config.min_seconds) {
        corpus.skipped.push_back(file.string() + ": shorter than " +
                                 std::to_string(config.min_seconds) + " s");
        continue;
      }
      if (!trial.empty()) seen_trials.push_back(trial);
      for (auto& f : clip.frames) ProjectToRobotJoints(skeleton, f);
      clip.motion_type = HeldoutType(config, trial);
      if (!clip.motion_type.empty()) {
        corpus.heldout.push_back(std::move(clip));
      } else {
        if (config.mirror) corpus.train.push_back(Mirror(clip));
        corpus.train.push_back(std::move(clip));
      }
    }
  }
  if (corpus.train.empty()) {
    throw std::runtime_error("no training clips found under '" + dir.string() + "'");
  }
  return corpus;
}

void SampleWindow(const std::vector<Clip>& clips, int frames, double p_short, std::mt19937_64& rng,
                  WindowPoses& out) {
  // Clip in proportion to its length (cumulative search).
  thread_local std::vector<double> cumulative;
  cumulative.resize(clips.size());
  double total = 0;
  for (size_t i = 0; i < clips.size(); ++i) {
    total += static_cast<double>(clips[i].frames.size());
    cumulative[i] = total;
  }
  const double r = std::uniform_real_distribution<double>(0, total)(rng);
  const size_t ci =
      std::min(clips.size() - 1,
               static_cast<size_t>(std::upper_bound(cumulative.begin(), cumulative.end(), r) -
                                   cumulative.begin()));
  const auto& clip = clips[ci].frames;
  const int n = static_cast<int>(clip.size());
  int valid = std::min(n, frames);
  if (std::uniform_real_distribution<double>(0, 1)(rng) < p_short) {
    valid = std::uniform_int_distribution<int>(std::min(valid, 10), valid)(rng);
  }
  const int start = std::uniform_int_distribution<int>(0, n - valid)(rng);
  out.valid = valid;
  out.clean.resize(static_cast<size_t>(frames));
  for (int f = 0; f < frames; ++f) out.clean[f] = clip[start + std::min(f, valid - 1)];
}

void EncodeWindow(const Skeleton& skeleton, const std::vector<BodyPose>& poses, int valid,
                  const BodyState& frame0_of, std::span<float> out) {
  const int frames = static_cast<int>(out.size() / kFeatureDim);
  const Canonical c = CanonicalFrame(frame0_of);
  BodyState s;
  for (int f = 0; f < frames; ++f) {
    if (f < valid) skeleton.ForwardKinematics(poses[f], s);
    EncodeFrame(s, c, out.subspan(static_cast<size_t>(f) * kFeatureDim, kFeatureDim));
  }
}

}  // namespace flam::reward_service
