#include "reward_service/reward/window_scorer.h"

#include <stdexcept>

namespace flam::reward_service {

void WindowScorer::Score(const std::vector<std::vector<BodyState>>& windows,
                         std::span<const uint64_t> seeds, std::vector<std::vector<FrameScore>>& out,
                         std::vector<std::vector<FrameView>>* views) {
  const int frames = prior_.frames();
  const size_t b = windows.size();
  if (seeds.size() != b) throw std::invalid_argument("WindowScorer: one seed per window");
  const size_t per = static_cast<size_t>(frames) * kFeatureDim;
  cond_.resize(b * per);
  recon_.resize(b * per);
  for (size_t i = 0; i < b; ++i) {
    const auto& w = windows[i];
    if (w.empty() || static_cast<int>(w.size()) > frames) {
      throw std::invalid_argument("WindowScorer: window of " + std::to_string(w.size()) +
                                  " frames; allowed is 1.." + std::to_string(frames));
    }
    const Canonical c = CanonicalFrame(w[0]);
    for (int f = 0; f < frames; ++f) {
      const BodyState& s = w[std::min<size_t>(static_cast<size_t>(f), w.size() - 1)];
      EncodeFrame(
          s, c,
          std::span<float>(&cond_[i * per + static_cast<size_t>(f) * kFeatureDim], kFeatureDim));
    }
  }
  prior_.Reconstruct(cond_, seeds, recon_);
  out.resize(b);
  if (views != nullptr) views->resize(b);
  JointPoses mapped, recon;
  for (size_t i = 0; i < b; ++i) {
    out[i].resize(windows[i].size());
    if (views != nullptr) (*views)[i].resize(windows[i].size());
    for (size_t f = 0; f < windows[i].size(); ++f) {
      const size_t at = i * per + f * kFeatureDim;
      DecodeFrame(std::span<const float>(&cond_[at], kFeatureDim), mapped);
      DecodeFrame(std::span<const float>(&recon_[at], kFeatureDim), recon);
      if (views == nullptr) {
        out[i][f] = ScoreFrame(config_, distance_, mapped, recon);
        continue;
      }
      FrameView& v = (*views)[i][f];
      out[i][f] = ScoreFrame(config_, distance_, mapped, recon, &v.marks);
      v.mapped = mapped.position;
      v.reconstructed = recon.position;
    }
  }
}

std::vector<WindowSpan> TileWindows(int begin, int end, int window) {
  std::vector<WindowSpan> spans;
  if (end <= begin) return spans;
  if (end - begin <= window) return {{begin, end - begin, begin}};
  int s = begin;
  for (; s + window <= end; s += window) spans.push_back({s, window, s});
  if (s < end) spans.push_back({end - window, window, s});
  return spans;
}

}  // namespace flam::reward_service
