// Hostile replay-buffer files (learner/tdmpc2/replay_buffer.h, what a resume loads): Load may
// reject a file with std::runtime_error and must then leave the buffer as it was; a file it accepts
// must leave a buffer that samples. With the first byte odd, the trailing checksum is made right.
#include <cstddef>
#include <cstdint>
#include <random>

#include "learner/tdmpc2/replay_buffer.h"
#include "tests/fuzz/fuzz_input.h"

namespace {
// The dims of the seed corpus (tests/fuzz/make_seeds.cc).
constexpr int kObs = 3, kAction = 2, kHorizon = 3;
constexpr int64_t kCapacity = 64;
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  if (data[0] % 2 == 1) bytes = flam::fuzz::WithTrailingChecksum(bytes);
  flam::fuzz::MemoryFile file(bytes.data(), bytes.size());
  flam::learner::ReplayBuffer buffer(kObs, kAction, kCapacity, kHorizon);
  try {
    buffer.Load(file.path());
  } catch (const std::runtime_error&) {
    if (buffer.Stats().transitions != 0) __builtin_trap();  // a failed load changed the buffer
    return 0;
  }
  std::mt19937_64 rng(1);
  flam::learner::Batch batch;
  buffer.Sample(4, rng, batch);
  return 0;
}
