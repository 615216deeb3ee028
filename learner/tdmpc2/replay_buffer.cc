#include "learner/tdmpc2/replay_buffer.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "common/checksum.h"

namespace flam::learner {
namespace {

constexpr char kMagic[8] = {'F', 'L', 'A', 'M', 'R', 'P', 'L', 'Y'};
// 1: complete episodes; 2: also the open episodes (their segments so far), so that a resumed
// learner continues them where they stopped.
constexpr uint32_t kFormatVersion = 2;

bool AllFinite(std::span<const float> v) {
  for (float x : v) {
    if (!std::isfinite(x)) return false;
  }
  return true;
}

// FNV-1a over the payload, to tell a corrupt file from a valid one.
using Checksum = common::Fnv1a64;

class Writer {
 public:
  explicit Writer(const std::filesystem::path& path)
      : out_(path, std::ios::binary | std::ios::trunc) {
    if (!out_) throw std::runtime_error("replay buffer: cannot write '" + path.string() + "'");
  }
  template <class T>
  void Put(const T& v) {
    Raw(&v, sizeof(T));
  }
  void Raw(const void* data, size_t n) {
    out_.write(static_cast<const char*>(data), static_cast<std::streamsize>(n));
    sum_.Add(data, n);
  }
  void Finish(const std::filesystem::path& path) {
    const uint64_t c = sum_.Value();
    out_.write(reinterpret_cast<const char*>(&c), sizeof(c));
    out_.close();
    if (!out_) {
      // errno is what the failed write or close left (a full disk: ENOSPC).
      throw std::runtime_error("replay buffer: writing '" + path.string() +
                               "' failed: " + std::strerror(errno));
    }
  }

 private:
  std::ofstream out_;
  Checksum sum_;
};

class Reader {
 public:
  explicit Reader(const std::filesystem::path& path) : path_(path), in_(path, std::ios::binary) {
    if (!in_) throw std::runtime_error("replay buffer: cannot open '" + path.string() + "'");
  }
  template <class T>
  T Get() {
    T v;
    Raw(&v, sizeof(T));
    return v;
  }
  void Raw(void* data, size_t n) {
    in_.read(static_cast<char*>(data), static_cast<std::streamsize>(n));
    if (static_cast<size_t>(in_.gcount()) != n) Fail("the file is truncated");
    sum_.Add(data, n);
  }
  void CheckEnd() {
    uint64_t stored = 0;
    in_.read(reinterpret_cast<char*>(&stored), sizeof(stored));
    if (in_.gcount() != sizeof(stored)) Fail("the file is truncated");
    if (stored != sum_.Value()) Fail("the checksum does not match (corrupt file)");
    if (in_.peek() != std::char_traits<char>::eof()) Fail("there is data after the end");
  }
  [[noreturn]] void Fail(const std::string& why) const {
    throw std::runtime_error("replay buffer file '" + path_.string() + "': " + why);
  }

 private:
  std::filesystem::path path_;
  std::ifstream in_;
  Checksum sum_;
};

struct FileHeader {
  uint32_t version = 0;
  int32_t obs_dim = 0;
  int32_t action_dim = 0;
  int32_t horizon = 0;
  int64_t episodes = 0;
};

struct EpisodeHeader {
  EpisodeKey key;
  int64_t steps = 0;
  bool terminated = false;
  bool truncated = false;
};

FileHeader ReadHeader(Reader& r) {
  char magic[8];
  r.Raw(magic, sizeof(magic));
  if (std::memcmp(magic, kMagic, sizeof(magic)) != 0) r.Fail("not a FLAM replay buffer file");
  const auto version = r.Get<uint32_t>();
  if (version < 1 || version > kFormatVersion) {
    r.Fail("format version " + std::to_string(version) + " is not supported (expected 1 to " +
           std::to_string(kFormatVersion) + ")");
  }
  FileHeader h;
  h.version = version;
  h.obs_dim = r.Get<int32_t>();
  h.action_dim = r.Get<int32_t>();
  h.horizon = r.Get<int32_t>();
  h.episodes = r.Get<int64_t>();
  if (h.episodes < 0) r.Fail("negative episode count");
  return h;
}

EpisodeHeader ReadEpisodeHeader(Reader& r) {
  EpisodeHeader e;
  e.key.actor = r.Get<uint64_t>();
  e.key.env = r.Get<uint64_t>();
  e.key.episode = r.Get<uint64_t>();
  e.steps = r.Get<int64_t>();
  e.terminated = r.Get<uint8_t>() != 0;
  e.truncated = r.Get<uint8_t>() != 0;
  if (e.steps < 1 || e.steps > (int64_t{1} << 40)) r.Fail("bad episode length");
  return e;
}

}  // namespace

const char* AppendStatusName(AppendStatus s) {
  switch (s) {
    case AppendStatus::kAppended:
      return "appended";
    case AppendStatus::kCommitted:
      return "committed";
    case AppendStatus::kBadSize:
      return "bad_size";
    case AppendStatus::kNonFinite:
      return "non_finite";
    case AppendStatus::kObsMismatch:
      return "obs_mismatch";
    case AppendStatus::kDuplicate:
      return "duplicate";
    case AppendStatus::kGap:
      return "gap";
    case AppendStatus::kTooLong:
      return "too_long";
  }
  return "unknown";
}

void Batch::Resize(int h, int b, int o, int a) {
  horizon = h;
  batch_size = b;
  obs_dim = o;
  action_dim = a;
  obs.resize(static_cast<size_t>(h + 1) * b * o);
  action.resize(static_cast<size_t>(h) * b * a);
  reward.resize(static_cast<size_t>(h) * b);
  terminated.resize(static_cast<size_t>(h) * b);
}

ReplayBuffer::ReplayBuffer(int obs_dim, int action_dim, int64_t capacity, int horizon)
    : obs_dim_(obs_dim), action_dim_(action_dim), capacity_(capacity), horizon_(horizon) {
  if (obs_dim <= 0 || action_dim <= 0 || horizon <= 0 || capacity < horizon + 1) {
    throw std::invalid_argument(
        "replay buffer: obs_dim, action_dim and horizon must be positive and capacity must hold "
        "horizon+1 entries (got obs_dim " +
        std::to_string(obs_dim) + ", action_dim " + std::to_string(action_dim) + ", capacity " +
        std::to_string(capacity) + ", horizon " + std::to_string(horizon) + ")");
  }
  // new float[] leaves the memory untouched, so the OS commits pages only as episodes arrive.
  obs_.reset(new float[static_cast<size_t>(capacity) * obs_dim]);
  action_.reset(new float[static_cast<size_t>(capacity) * action_dim]);
  reward_.reset(new float[capacity]);
  terminated_.reset(new float[capacity]);
}

int64_t ReplayBuffer::ValidStarts(int64_t entries) const {
  return std::max<int64_t>(0, entries - horizon_);
}

void ReplayBuffer::Count(AppendStatus s) {
  std::lock_guard lock(open_mutex_);
  ++rejected_[s];
}

AppendStatus ReplayBuffer::Append(const Segment& s) {
  const size_t o = obs_dim_;
  const size_t a = action_dim_;
  const size_t n = s.reward.size();
  if (n == 0 || s.obs.size() != (n + 1) * o || s.action.size() != n * a) {
    Count(AppendStatus::kBadSize);
    return AppendStatus::kBadSize;
  }
  if (!AllFinite(s.obs) || !AllFinite(s.action) || !AllFinite(s.reward)) {
    Count(AppendStatus::kNonFinite);
    return AppendStatus::kNonFinite;
  }
  OpenEpisode done;
  {
    std::lock_guard lock(open_mutex_);
    auto it = open_.find(s.key);
    const int64_t stored = it == open_.end() ? 0 : it->second.steps;
    AppendStatus reject = AppendStatus::kAppended;
    if (static_cast<int64_t>(s.first_step) < stored || (it != open_.end() && s.first_step == 0)) {
      reject = AppendStatus::kDuplicate;
    } else if (static_cast<int64_t>(s.first_step) > stored) {
      reject = AppendStatus::kGap;
    } else if (it != open_.end() &&
               !std::equal(s.obs.begin(), s.obs.begin() + o, it->second.obs.end() - o)) {
      reject = AppendStatus::kObsMismatch;
    } else if (stored + static_cast<int64_t>(n) + 1 > capacity_) {
      reject = AppendStatus::kTooLong;
      if (it != open_.end()) {
        pool_.push_back(std::move(it->second));
        open_.erase(it);
      }
    }
    if (reject != AppendStatus::kAppended) {
      ++rejected_[reject];
      return reject;
    }
    if (it == open_.end()) {
      OpenEpisode fresh;
      if (!pool_.empty()) {
        fresh = std::move(pool_.back());
        pool_.pop_back();
      }
      fresh.obs.clear();
      fresh.action.clear();
      fresh.reward.clear();
      fresh.steps = 0;
      it = open_.emplace(s.key, std::move(fresh)).first;
      it->second.obs.insert(it->second.obs.end(), s.obs.begin(), s.obs.begin() + o);
    }
    OpenEpisode& e = it->second;
    e.obs.insert(e.obs.end(), s.obs.begin() + o, s.obs.end());
    e.action.insert(e.action.end(), s.action.begin(), s.action.end());
    e.reward.insert(e.reward.end(), s.reward.begin(), s.reward.end());
    e.steps += static_cast<int64_t>(n);
    if (!s.last) return AppendStatus::kAppended;
    done = std::move(e);
    open_.erase(it);
  }
  {
    std::unique_lock lock(ring_mutex_);
    CommitLocked(s.key, done.obs.data(), done.action.data(), done.reward.data(), done.steps,
                 s.terminated, s.truncated);
  }
  std::lock_guard lock(open_mutex_);
  pool_.push_back(std::move(done));
  return AppendStatus::kCommitted;
}

AppendStatus ReplayBuffer::AddEpisode(const EpisodeKey& key, std::span<const float> obs,
                                      std::span<const float> action, std::span<const float> reward,
                                      bool terminated, bool truncated) {
  return Append({key, 0, obs, action, reward, /*last=*/true, terminated, truncated});
}

bool ReplayBuffer::AbandonEpisode(const EpisodeKey& key) {
  std::lock_guard lock(open_mutex_);
  auto it = open_.find(key);
  if (it == open_.end()) return false;
  pool_.push_back(std::move(it->second));
  open_.erase(it);
  return true;
}

void ReplayBuffer::CommitLocked(const EpisodeKey& key, const float* obs, const float* action,
                                const float* reward, int64_t steps, bool terminated,
                                bool truncated) {
  const int64_t entries = steps + 1;
  while (!episodes_.empty() && head_ + entries - episodes_.front().start > capacity_) {
    transitions_ -= episodes_.front().entries - 1;
    episodes_.pop_front();
    ++evicted_;
  }
  const size_t o = obs_dim_;
  const size_t a = action_dim_;
  for (int64_t k = 0; k < entries; ++k) {
    const size_t slot = static_cast<size_t>((head_ + k) % capacity_);
    std::memcpy(&obs_[slot * o], obs + k * o, o * sizeof(float));
    if (k == 0) {
      // Entry 0 has no incoming transition (the reference stores NaN); it is never read.
      std::fill_n(&action_[slot * a], a, 0.0f);
      reward_[slot] = 0.0f;
      terminated_[slot] = 0.0f;
    } else {
      std::memcpy(&action_[slot * a], action + (k - 1) * a, a * sizeof(float));
      reward_[slot] = reward[k - 1];
      terminated_[slot] = (terminated && k == steps) ? 1.0f : 0.0f;
    }
  }
  episodes_.push_back({key, head_, entries, next_starts_, terminated, truncated});
  head_ += entries;
  next_starts_ += ValidStarts(entries);
  transitions_ += steps;
}

bool ReplayBuffer::Sample(int batch_size, std::mt19937_64& rng, Batch& batch) const {
  std::shared_lock lock(ring_mutex_);
  if (episodes_.empty()) return false;
  const int64_t first = episodes_.front().starts_before;
  const int64_t total = next_starts_ - first;
  if (total <= 0) return false;
  const int h = horizon_;
  if (batch.horizon != h || batch.batch_size != batch_size || batch.obs_dim != obs_dim_ ||
      batch.action_dim != action_dim_) {
    batch.Resize(h, batch_size, obs_dim_, action_dim_);
  }
  const size_t o = obs_dim_;
  const size_t a = action_dim_;
  const size_t b_count = batch_size;
  std::uniform_int_distribution<int64_t> pick(0, total - 1);
  for (size_t b = 0; b < b_count; ++b) {
    const int64_t u = first + pick(rng);
    // The last episode whose starts_before <= u holds start u (episodes with no valid start
    // share starts_before with their successor and are skipped by upper_bound).
    auto it = std::upper_bound(
        episodes_.begin(), episodes_.end(), u,
        [](int64_t value, const StoredEpisode& e) { return value < e.starts_before; });
    const StoredEpisode& e = *(it - 1);
    const int64_t start = e.start + (u - e.starts_before);
    for (int t = 0; t <= h; ++t) {
      const size_t slot = static_cast<size_t>((start + t) % capacity_);
      std::memcpy(&batch.obs[(t * b_count + b) * o], &obs_[slot * o], o * sizeof(float));
      if (t == 0) continue;
      const size_t row = (t - 1) * b_count + b;
      std::memcpy(&batch.action[row * a], &action_[slot * a], a * sizeof(float));
      batch.reward[row] = reward_[slot];
      batch.terminated[row] = terminated_[slot];
    }
  }
  return true;
}

ReplayStats ReplayBuffer::Stats() const {
  ReplayStats s;
  {
    std::shared_lock lock(ring_mutex_);
    s.episodes = static_cast<int64_t>(episodes_.size());
    s.transitions = transitions_;
    s.valid_starts = episodes_.empty() ? 0 : next_starts_ - episodes_.front().starts_before;
    s.evicted_episodes = evicted_;
  }
  std::lock_guard lock(open_mutex_);
  s.open_episodes = static_cast<int64_t>(open_.size());
  for (const auto& [status, count] : rejected_) s.rejected[AppendStatusName(status)] = count;
  return s;
}

void ReplayBuffer::Save(const std::filesystem::path& path) const {
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::shared_lock lock(ring_mutex_);
    Writer w(tmp);
    w.Raw(kMagic, sizeof(kMagic));
    w.Put(kFormatVersion);
    w.Put(static_cast<int32_t>(obs_dim_));
    w.Put(static_cast<int32_t>(action_dim_));
    w.Put(static_cast<int32_t>(horizon_));
    w.Put(static_cast<int64_t>(episodes_.size()));
    const size_t o = obs_dim_;
    const size_t a = action_dim_;
    for (const StoredEpisode& e : episodes_) {
      w.Put(e.key.actor);
      w.Put(e.key.env);
      w.Put(e.key.episode);
      w.Put(static_cast<int64_t>(e.entries - 1));
      w.Put(static_cast<uint8_t>(e.terminated));
      w.Put(static_cast<uint8_t>(e.truncated));
      for (int64_t k = 0; k < e.entries; ++k) {
        w.Raw(&obs_[static_cast<size_t>((e.start + k) % capacity_) * o], o * sizeof(float));
      }
      for (int64_t k = 1; k < e.entries; ++k) {
        w.Raw(&action_[static_cast<size_t>((e.start + k) % capacity_) * a], a * sizeof(float));
      }
      for (int64_t k = 1; k < e.entries; ++k) {
        w.Raw(&reward_[static_cast<size_t>((e.start + k) % capacity_)], sizeof(float));
      }
    }
    // The open episodes: key, steps so far, then their obs, actions and rewards as staged.
    std::lock_guard open_lock(open_mutex_);
    w.Put(static_cast<int64_t>(open_.size()));
    for (const auto& [key, e] : open_) {
      w.Put(key.actor);
      w.Put(key.env);
      w.Put(key.episode);
      w.Put(e.steps);
      w.Raw(e.obs.data(), e.obs.size() * sizeof(float));
      w.Raw(e.action.data(), e.action.size() * sizeof(float));
      w.Raw(e.reward.data(), e.reward.size() * sizeof(float));
    }
    w.Finish(tmp);
  }
  std::filesystem::rename(tmp, path);
}

void ReplayBuffer::Load(const std::filesystem::path& path) {
  const size_t o = obs_dim_;
  const size_t a = action_dim_;
  // Pass 1 checks structure, dims and checksum without touching the buffer.
  {
    Reader r(path);
    const FileHeader h = ReadHeader(r);
    if (h.obs_dim != obs_dim_ || h.action_dim != action_dim_) {
      r.Fail("it holds obs_dim " + std::to_string(h.obs_dim) + " / action_dim " +
             std::to_string(h.action_dim) + ", this buffer has " + std::to_string(obs_dim_) +
             " / " + std::to_string(action_dim_));
    }
    std::vector<float> scratch;
    for (int64_t i = 0; i < h.episodes; ++i) {
      const EpisodeHeader e = ReadEpisodeHeader(r);
      if (e.steps + 1 > capacity_) r.Fail("an episode is longer than the buffer capacity");
      scratch.resize(std::max((e.steps + 1) * o, e.steps * a));
      r.Raw(scratch.data(), (e.steps + 1) * o * sizeof(float));
      r.Raw(scratch.data(), e.steps * a * sizeof(float));
      r.Raw(scratch.data(), e.steps * sizeof(float));
    }
    if (h.version >= 2) {
      const auto n_open = r.Get<int64_t>();
      if (n_open < 0) r.Fail("negative open-episode count");
      for (int64_t i = 0; i < n_open; ++i) {
        EpisodeKey key;
        key.actor = r.Get<uint64_t>();
        key.env = r.Get<uint64_t>();
        key.episode = r.Get<uint64_t>();
        const auto steps = r.Get<int64_t>();
        // steps >= capacity_, not steps + 1 > capacity_: a forged INT64_MAX must not overflow
        // (found by tests/fuzz/replay_fuzzer).
        if (steps < 1 || steps >= capacity_) r.Fail("an open episode has a bad length");
        scratch.resize(std::max((steps + 1) * o, steps * a));
        r.Raw(scratch.data(), (steps + 1) * o * sizeof(float));
        r.Raw(scratch.data(), steps * a * sizeof(float));
        r.Raw(scratch.data(), steps * sizeof(float));
      }
    }
    r.CheckEnd();
  }
  // Pass 2 replaces the contents.
  Reader r(path);
  const FileHeader h = ReadHeader(r);
  std::unique_lock lock(ring_mutex_);
  episodes_.clear();
  head_ = 0;
  next_starts_ = 0;
  transitions_ = 0;
  std::vector<float> obs, action, reward;
  for (int64_t i = 0; i < h.episodes; ++i) {
    const EpisodeHeader e = ReadEpisodeHeader(r);
    obs.resize((e.steps + 1) * o);
    action.resize(e.steps * a);
    reward.resize(e.steps);
    r.Raw(obs.data(), obs.size() * sizeof(float));
    r.Raw(action.data(), action.size() * sizeof(float));
    r.Raw(reward.data(), reward.size() * sizeof(float));
    CommitLocked(e.key, obs.data(), action.data(), reward.data(), e.steps, e.terminated,
                 e.truncated);
  }
  std::lock_guard open_lock(open_mutex_);
  open_.clear();
  if (h.version >= 2) {
    const auto n_open = r.Get<int64_t>();
    for (int64_t i = 0; i < n_open; ++i) {
      EpisodeKey key;
      key.actor = r.Get<uint64_t>();
      key.env = r.Get<uint64_t>();
      key.episode = r.Get<uint64_t>();
      OpenEpisode e;
      e.steps = r.Get<int64_t>();
      e.obs.resize(static_cast<size_t>(e.steps + 1) * o);
      e.action.resize(static_cast<size_t>(e.steps) * a);
      e.reward.resize(static_cast<size_t>(e.steps));
      r.Raw(e.obs.data(), e.obs.size() * sizeof(float));
      r.Raw(e.action.data(), e.action.size() * sizeof(float));
      r.Raw(e.reward.data(), e.reward.size() * sizeof(float));
      open_[key] = std::move(e);
    }
  }
}

}  // namespace flam::learner
