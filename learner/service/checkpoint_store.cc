#include "learner/service/checkpoint_store.h"

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/atomic_file.h"
#include "common/checksum.h"
#include "common/log.h"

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

std::string Hex(uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016" PRIx64, v);
  return buf;
}

void RemoveInterrupted(const std::filesystem::path& dir) {
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    if (entry.path().extension() == ".tmp") std::filesystem::remove_all(entry.path(), ec);
  }
}

// Writes dir/MANIFEST: "<checksum> <size> <name>" per file, then "manifest <checksum of those
// lines>".
void WriteManifest(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.is_regular_file()) names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  std::string body;
  for (const auto& name : names) {
    uint64_t size = 0;
    const uint64_t sum = common::Fnv1a64OfFile(dir / name, &size);
    body += Hex(sum) + " " + std::to_string(size) + " " + name + "\n";
  }
  const std::string text =
      body + "manifest " + Hex(common::Fnv1a64Of(body.data(), body.size())) + "\n";
  const auto path = dir / kCheckpointManifest;
  common::WriteFileAtomically(path, text);
}

}  // namespace

CheckpointStore::CheckpointStore(const std::filesystem::path& run_dir, int keep)
    : dir_(run_dir / "checkpoints"), keep_(std::max(keep, 1)) {
  std::filesystem::create_directories(dir_);
  RemoveInterrupted(dir_);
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

std::optional<std::string> CheckpointStore::Verify(const std::filesystem::path& dir) {
  std::ifstream in(dir / kCheckpointManifest, std::ios::binary);
  if (!in) return "no MANIFEST";
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const size_t last = text.rfind("manifest ");
  if (last == std::string::npos || (last != 0 && text[last - 1] != '\n')) {
    return "MANIFEST is incomplete";
  }
  const std::string body = text.substr(0, last);
  std::string stored = text.substr(last + 9);
  while (!stored.empty() && (stored.back() == '\n' || stored.back() == '\r')) stored.pop_back();
  if (stored != Hex(common::Fnv1a64Of(body.data(), body.size()))) {
    return "MANIFEST does not match its own checksum";
  }
  std::istringstream lines(body);
  std::string line;
  int files = 0;
  while (std::getline(lines, line)) {
    std::istringstream f(line);
    std::string sum, name;
    uint64_t size = 0;
    if (!(f >> sum >> size >> name)) return "MANIFEST has a malformed line";
    // A plain file name of this directory: no path (a "/" or an absolute name would read files
    // elsewhere), no NUL (the OS would see a shorter name than the manifest vouches for).
    if (name.find_first_of(std::string_view("/\0", 2)) != std::string::npos || name == "." ||
        name == "..") {
      return "MANIFEST names '" + name.substr(0, name.find('\0')) +
             "...', which is not a file name of the checkpoint directory";
    }
    const auto path = dir / name;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return name + " is missing";
    uint64_t actual = 0;
    std::string actual_sum;
    try {
      actual_sum = Hex(common::Fnv1a64OfFile(path, &actual));
    } catch (const std::exception& e) {
      return e.what();
    }
    if (actual != size) {
      return name + " has " + std::to_string(actual) + " bytes, the manifest says " +
             std::to_string(size);
    }
    if (actual_sum != sum) return name + " does not match its checksum";
    ++files;
  }
  if (files == 0) return "MANIFEST lists no file";
  return std::nullopt;
}

std::optional<std::filesystem::path> CheckpointStore::NewestIntact() const {
  const auto all = List();
  for (auto it = all.rbegin(); it != all.rend(); ++it) {
    const auto why = Verify(it->second);
    if (!why) return it->second;
    spdlog::warn("checkpoint {} is damaged ({}); trying an older one", it->second.string(), *why);
  }
  return std::nullopt;
}

std::filesystem::path CheckpointStore::Write(
    const std::function<void(const std::filesystem::path&)>& write) {
  const auto all = List();
  const int64_t next = all.empty() ? 1 : all.back().first + 1;
  char name[32];
  std::snprintf(name, sizeof name, "%s%06lld", kPrefix.data(), static_cast<long long>(next));
  std::filesystem::path final_dir = dir_ / name;  // not const: returned by move
  const std::filesystem::path tmp = dir_ / (std::string(name) + ".tmp");
  try {
    std::filesystem::remove_all(tmp);
    std::filesystem::create_directories(tmp);
    write(tmp);
    WriteManifest(tmp);
    std::filesystem::rename(tmp, final_dir);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove_all(tmp, ignored);
    throw;
  }
  // Older checkpoints beyond `keep`, and leftovers of interrupted writes.
  auto complete = List();
  for (size_t i = 0; i + static_cast<size_t>(keep_) < complete.size(); ++i) {
    std::filesystem::remove_all(complete[i].second);
  }
  RemoveInterrupted(dir_);
  return final_dir;
}

}  // namespace flam::learner
