// Hostile motion-prior model files (reward_service/prior/model_file.h): ReadModelFile may reject a
// file with ModelFileError, nothing else. With the first byte odd, the file's trailing checksum is
// made right first, so that the header and tensor table are fuzzed, not only the hash check.
#include <cstddef>
#include <cstdint>

#include "reward_service/prior/model_file.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  if (data[0] % 2 == 1) bytes = flam::fuzz::WithTrailingChecksum(bytes);
  flam::fuzz::MemoryFile file(bytes.data(), bytes.size());
  try {
    flam::reward_service::ReadModelFile(file.path());
  } catch (const flam::reward_service::ModelFileError&) {
  }
  return 0;
}
