// Replay buffer of whole episodes for TD-MPC2: sampling of length-(H+1) sub-trajectories inside one
// episode, uniform over valid start transitions; bounded capacity with FIFO eviction of whole
// episodes; episodes arrive piece by piece (segments) from any thread. Plain C++.
//
// Storage follows the reference (common/buffer.py, docs/tdmpc2.md §5): an episode of T transitions
// is T+1 entries; entry 0 holds obs_0, entry t holds (obs_t, a_{t-1}, r_{t-1}, terminated_{t-1}).
// `capacity` counts entries, as torchrl's LazyTensorStorage does.
//
// Differences from the reference, on purpose:
//  * torchrl's SliceSampler picks an episode uniformly, then a start inside it; here every valid
//    start transition (t with t + H <= T) of every stored episode is equally likely, so a
//    transition of a short (early-terminated) episode is not over-sampled relative to one of a long
//    episode.
//  * An episode becomes sampleable when its last segment arrives (the reference also adds whole
//    episodes at their end); an episode still open takes memory but is never sampled.
#pragma once

#include <cstdint>
#include <deque>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <random>
#include <shared_mutex>
#include <span>
#include <string>
#include <vector>

namespace flam::learner {

// Identity of an episode: the DDS learner keys segments by (actor, env, episode).
struct EpisodeKey {
  uint64_t actor = 0;
  uint64_t env = 0;
  uint64_t episode = 0;
  friend auto operator<=>(const EpisodeKey&, const EpisodeKey&) = default;
};

// One piece of an episode: n >= 1 consecutive transitions starting at transition `first_step`.
struct Segment {
  EpisodeKey key;
  uint64_t first_step = 0;        // 0 for the first segment, then the transitions before this one
  std::span<const float> obs;     // (n+1) x obs_dim; row 0 repeats the previous segment's last row
  std::span<const float> action;  // n x action_dim
  std::span<const float> reward;  // n
  bool last = false;              // this segment ends the episode
  bool terminated = false;        // with `last`: the task terminated it (not the time limit)
  bool truncated = false;         // with `last`: the time limit ended it
};

enum class AppendStatus {
  kAppended,     // stored; the episode stays open
  kCommitted,    // stored and the episode is complete and sampleable
  kBadSize,      // sequence lengths do not match n and the dims
  kNonFinite,    // NaN or Inf in obs, action or reward
  kObsMismatch,  // row 0 differs from the last row of the previous segment
  kDuplicate,    // first_step is behind what is stored (a re-sent segment)
  kGap,          // first_step is ahead of what is stored (a segment was lost)
  kTooLong,      // the episode would not fit in the capacity
};
const char* AppendStatusName(AppendStatus s);
inline bool Accepted(AppendStatus s) {
  return s == AppendStatus::kAppended || s == AppendStatus::kCommitted;
}

// A sampled batch, time-major as the reference's _prepare_batch returns it.
struct Batch {
  int horizon = 0;
  int batch_size = 0;
  int obs_dim = 0;
  int action_dim = 0;
  std::vector<float> obs;         // (H+1) x B x obs_dim
  std::vector<float> action;      // H x B x action_dim
  std::vector<float> reward;      // H x B
  std::vector<float> terminated;  // H x B: 1 where the transition ended its episode by termination
  void Resize(int horizon, int batch_size, int obs_dim, int action_dim);
};

struct ReplayStats {
  int64_t episodes = 0;       // complete episodes stored
  int64_t transitions = 0;    // transitions in them
  int64_t valid_starts = 0;   // sampleable sub-trajectory starts
  int64_t open_episodes = 0;  // episodes with segments but no last segment yet
  int64_t evicted_episodes = 0;
  std::map<std::string, int64_t> rejected;  // by AppendStatusName
};

class ReplayBuffer {
 public:
  // capacity: entries (transitions + one per episode). horizon: sub-trajectories are horizon+1
  // entries long. Memory for `capacity` entries is reserved up front (pages are touched lazily).
  ReplayBuffer(int obs_dim, int action_dim, int64_t capacity, int horizon);
  ReplayBuffer(const ReplayBuffer&) = delete;
  ReplayBuffer& operator=(const ReplayBuffer&) = delete;

  int obs_dim() const { return obs_dim_; }
  int action_dim() const { return action_dim_; }
  int horizon() const { return horizon_; }
  int64_t capacity() const { return capacity_; }

  // Thread-safe. A rejected segment changes nothing and is counted by kind; kTooLong also drops the
  // open episode. Evicts the oldest complete episodes when a completed one needs room.
  AppendStatus Append(const Segment& segment);
  // A whole episode in one call (first_step 0, last).
  AppendStatus AddEpisode(const EpisodeKey& key, std::span<const float> obs,
                          std::span<const float> action, std::span<const float> reward,
                          bool terminated, bool truncated);
  // Forgets an open episode (its actor went away). Returns whether there was one.
  bool AbandonEpisode(const EpisodeKey& key);

  // Fills `batch` (resized once to batch_size x horizon) with batch_size sub-trajectories drawn
  // uniformly over valid start transitions. Thread-safe with Append. Returns false, leaving `batch`
  // unspecified, when no complete episode has horizon+1 entries yet.
  bool Sample(int batch_size, std::mt19937_64& rng, Batch& batch) const;

  ReplayStats Stats() const;

  // Writes the complete episodes and the open ones (their segments so far) to `path` (temp file +
  // rename).
  void Save(const std::filesystem::path& path) const;
  // Replaces the complete and open episodes with those in `path` (FIFO eviction applies if the
  // file holds more than the capacity; a version-1 file has no open episodes). Throws
  // std::runtime_error naming the problem for a missing, foreign, truncated or corrupt file or
  // mismatched dims; the buffer is unchanged then.
  void Load(const std::filesystem::path& path);

 private:
  struct StoredEpisode {
    EpisodeKey key;
    int64_t start = 0;          // absolute entry index of entry 0 (ring slot = start % capacity)
    int64_t entries = 0;        // T + 1
    int64_t starts_before = 0;  // valid starts in all episodes committed before this one
    bool terminated = false;
    bool truncated = false;
  };
  struct OpenEpisode {
    std::vector<float> obs;
    std::vector<float> action;
    std::vector<float> reward;
    int64_t steps = 0;
  };

  int64_t ValidStarts(int64_t entries) const;
  // Copies an episode of `steps` transitions into the ring; caller holds ring_mutex_ exclusively.
  void CommitLocked(const EpisodeKey& key, const float* obs, const float* action,
                    const float* reward, int64_t steps, bool terminated, bool truncated);
  void Count(AppendStatus s);

  const int obs_dim_;
  const int action_dim_;
  const int64_t capacity_;
  const int horizon_;

  mutable std::shared_mutex ring_mutex_;  // guards everything below down to next_starts_
  std::unique_ptr<float[]> obs_;
  std::unique_ptr<float[]> action_;
  std::unique_ptr<float[]> reward_;
  std::unique_ptr<float[]> terminated_;
  std::deque<StoredEpisode> episodes_;  // oldest first
  int64_t head_ = 0;                    // absolute index of the next free entry
  int64_t next_starts_ = 0;             // valid starts committed so far (monotonic)
  int64_t transitions_ = 0;
  int64_t evicted_ = 0;

  mutable std::mutex open_mutex_;  // guards open_, pool_, rejected_
  std::map<EpisodeKey, OpenEpisode> open_;
  std::vector<OpenEpisode> pool_;  // recycled staging buffers (keep their capacity)
  std::map<AppendStatus, int64_t> rejected_;
};

}  // namespace flam::learner
