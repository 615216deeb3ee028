// Hostile checkpoint manifests (learner/service/checkpoint_store.h): Verify of a directory whose
// MANIFEST is the input (beside one file, "weights.bin") returns a reason or nullopt, never throws
// or crashes, and never reads outside the directory. With the first byte odd, the manifest's own
// checksum line is made right, so that its file lines are fuzzed.
#include <unistd.h>

#include <cinttypes>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "common/checksum.h"
#include "learner/service/checkpoint_store.h"

namespace {

const std::filesystem::path& Dir() {
  static const std::filesystem::path dir = [] {
    char tmpl[] = "/tmp/flam-fuzz-checkpoint-XXXXXX";
    const std::filesystem::path d = mkdtemp(tmpl);
    std::ofstream(d / "weights.bin") << "weights";
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  if (data[0] % 2 == 1) {
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016" PRIx64,
                  flam::common::Fnv1a64Of(text.data(), text.size()));
    text += "manifest " + std::string(hex) + "\n";
  }
  std::ofstream(Dir() / flam::learner::kCheckpointManifest, std::ios::binary | std::ios::trunc)
      << text;
  if (flam::learner::CheckpointStore::Verify(Dir())) return 0;
  // Intact: every file it vouched for is a plain name inside the directory.
  std::istringstream lines(text.substr(0, text.rfind("manifest ")));
  for (std::string line; std::getline(lines, line);) {
    std::istringstream f(line);
    std::string sum, name;
    uint64_t size = 0;  // parsed as Verify parses it
    f >> sum >> size >> name;
    if (name.find('/') != std::string::npos || name == "." || name == "..") __builtin_trap();
  }
  return 0;
}
