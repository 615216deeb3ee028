// What the libFuzzer harnesses share: the fuzzer's bytes as a file that the readers under test open
// by path (an anonymous memory file, /proc/self/fd/N, nothing on disk), and a split of one input
// into two files.
#pragma once

#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include "common/checksum.h"

namespace flam::fuzz {

class MemoryFile {
 public:
  MemoryFile(const void* data, size_t size) : fd_(memfd_create("flam-fuzz", MFD_CLOEXEC)) {
    if (fd_ < 0) throw std::runtime_error("memfd_create failed");
    const char* p = static_cast<const char*>(data);
    while (size > 0) {
      const ssize_t n = write(fd_, p, size);
      if (n <= 0) throw std::runtime_error("writing the memory file failed");
      p += n;
      size -= static_cast<size_t>(n);
    }
  }
  ~MemoryFile() { close(fd_); }
  MemoryFile(const MemoryFile&) = delete;
  MemoryFile& operator=(const MemoryFile&) = delete;

  std::filesystem::path path() const { return "/proc/self/fd/" + std::to_string(fd_); }

 private:
  int fd_;
};

// The input split at the first `separator` (the second part empty when there is none).
inline std::pair<std::string_view, std::string_view> Split(const uint8_t* data, size_t size,
                                                           std::string_view separator) {
  const std::string_view all(reinterpret_cast<const char*>(data), size);
  const size_t at = all.find(separator);
  if (at == std::string_view::npos) return {all, {}};
  return {all.substr(0, at), all.substr(at + separator.size())};
}

// `bytes` with its last 8 bytes replaced by the FNV-1a 64 hash of the bytes before them, as the
// project's binary files end (common/checksum.h): lets the fuzzer reach past the checksum.
inline std::string WithTrailingChecksum(std::string_view bytes) {
  std::string out(bytes);
  if (out.size() < 8) return out;
  const uint64_t sum = common::Fnv1a64Of(out.data(), out.size() - 8);
  for (int i = 0; i < 8; ++i) out[out.size() - 8 + i] = static_cast<char>((sum >> (8 * i)) & 0xff);
  return out;
}

}  // namespace flam::fuzz
