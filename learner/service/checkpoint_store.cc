#include "learner/service/checkpoint_store.h"

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

namespace flam::learner {
namespace {

constexpr std::string_view kPrefix = "checkpoint-";

// The number of a complete checkpoint directory name, or -1.
int64_t CheckpointNumber(const std::string& name) {
  if (!name.starts_with(kPrefix)) return -1;
  const std::string digits = name.substr(kPrefix.size());
  if (digits.empty() || digits.size() > 15) return -1;
  for (char c : digits) {
    if (c < '0' || c > '9') return -1;
  }
  return std::stoll(digits);
}

}  // namespace

CheckpointStore::CheckpointStore(const std::filesystem::path& run_dir, int keep)
    : dir_(run_dir / "checkpoints"), keep_(std::max(keep, 1)) {
  std::filesystem::create_directories(dir_);
}

std::vector<std::pair<int64_t, std::filesystem::path>> CheckpointStore::List() const {
  std::vector<std::pair<int64_t, std::filesystem::path>> out;
  for (const auto& entry : std::filesystem::directory_iterator(dir_)) {
    if (!entry.is_directory()) continue;
    const int64_t n = CheckpointNumber(entry.path().filename().string());
    if (n >= 0) out.emplace_back(n, entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::optional<std::filesystem::path> CheckpointStore::Newest() const {
  const auto all = List();
  if (all.empty()) return std::nullopt;
  return all.back().second;
}

std::filesystem::path CheckpointStore::Write(
    const std::function<void(const std::filesystem::path&)>& write) {
  const auto all = List();
  const int64_t next = all.empty() ? 1 : all.back().first + 1;
  char name[32];
  std::snprintf(name, sizeof name, "%s%06lld", kPrefix.data(), static_cast<long long>(next));
  std::filesystem::path final_dir = dir_ / name;  // not const: returned by move
  const std::filesystem::path tmp = dir_ / (std::string(name) + ".tmp");
  std::filesystem::remove_all(tmp);
  std::filesystem::create_directories(tmp);
  try {
    write(tmp);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove_all(tmp, ignored);
    throw;
  }
  std::filesystem::rename(tmp, final_dir);
  // Older checkpoints beyond `keep`, and leftovers of interrupted writes.
  auto complete = List();
  for (size_t i = 0; i + static_cast<size_t>(keep_) < complete.size(); ++i) {
    std::filesystem::remove_all(complete[i].second);
  }
  for (const auto& entry : std::filesystem::directory_iterator(dir_)) {
    if (entry.path().extension() == ".tmp") std::filesystem::remove_all(entry.path());
  }
  return final_dir;
}

}  // namespace flam::learner
