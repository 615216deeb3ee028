// The learner's checkpoints in run_dir/checkpoints/: one directory per checkpoint
// (checkpoint-000001, ...), written as checkpoint-<n>.tmp and renamed when complete, so a crash
// while writing leaves the previous checkpoints intact; the newest `keep` are kept.
//
// Every checkpoint proves itself: its last file, MANIFEST, lists the FNV-1a 64 checksum and size
// of every other file (agent.pt holds the counters) and ends with the checksum of the list. A
// checkpoint whose manifest is missing, damaged or disagrees with a file is skipped on load, with
// one line naming why, and the newest intact one is used.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace flam::learner {

class CheckpointStore {
 public:
  // Creates run_dir/checkpoints and removes what interrupted writes left (*.tmp). Throws
  // std::filesystem::filesystem_error.
  CheckpointStore(const std::filesystem::path& run_dir, int keep);

  // The newest complete checkpoint directory (intact or not), or nullopt when there is none.
  std::optional<std::filesystem::path> Newest() const;

  // The newest checkpoint that passes Verify, logging one line for every newer one skipped, or
  // nullopt when none does.
  std::optional<std::filesystem::path> NewestIntact() const;

  // Why `dir` is not an intact checkpoint, or nullopt when it is.
  static std::optional<std::string> Verify(const std::filesystem::path& dir);

  // Calls `write` with an empty temporary directory, writes its MANIFEST, renames it to the next
  // checkpoint-<n>, removes the older checkpoints beyond `keep` and returns the new directory. An
  // exception from `write` (or from writing the manifest) removes the temporary directory and
  // propagates; the previous checkpoints are untouched.
  std::filesystem::path Write(const std::function<void(const std::filesystem::path&)>& write);

  const std::filesystem::path& dir() const { return dir_; }

 private:
  // Complete checkpoints, oldest first, with their numbers.
  std::vector<std::pair<int64_t, std::filesystem::path>> List() const;

  std::filesystem::path dir_;
  int keep_;
};

inline constexpr const char* kCheckpointManifest = "MANIFEST";

}  // namespace flam::learner
