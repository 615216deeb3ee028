// FNV-1a 64, the checksum every project file format uses to tell a complete, unchanged file from a
// truncated or corrupt one (replay buffers, model files, checkpoint manifests). Not a
// cryptographic hash: it detects accidents, not tampering.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>

namespace flam::common {

class Fnv1a64 {
 public:
  void Add(const void* data, size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < n; ++i) h_ = (h_ ^ p[i]) * 0x100000001B3ULL;
  }
  uint64_t Value() const { return h_; }

 private:
  uint64_t h_ = 0xCBF29CE484222325ULL;
};

inline uint64_t Fnv1a64Of(const void* data, size_t n) {
  Fnv1a64 h;
  h.Add(data, n);
  return h.Value();
}

// The checksum and size of a whole file. Throws std::runtime_error naming the file when it cannot
// be read.
uint64_t Fnv1a64OfFile(const std::filesystem::path& path, uint64_t* size = nullptr);

}  // namespace flam::common
