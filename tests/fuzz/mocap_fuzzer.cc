// Hostile motion-capture files: the first byte picks the reader, BVH (reward_service/motion/bvh.h)
// or CMU ASF/AMC (asf_amc.h; the input is the ASF, then kAmcSeparator, then the AMC). A reader may
// reject the file with MocapError, nothing else: no crash, no other exception, no hang.
#include <cstddef>
#include <cstdint>

#include "reward_service/motion/asf_amc.h"
#include "reward_service/motion/bvh.h"
#include "tests/fuzz/fuzz_input.h"

namespace {
constexpr std::string_view kAmcSeparator = "\n#AMC#\n";
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  try {
    if (data[0] % 2 == 0) {
      flam::fuzz::MemoryFile bvh(data + 1, size - 1);
      flam::reward_service::ReadBvh(bvh.path());
    } else {
      const auto [asf_text, amc_text] = flam::fuzz::Split(data + 1, size - 1, kAmcSeparator);
      flam::fuzz::MemoryFile asf(asf_text.data(), asf_text.size());
      flam::fuzz::MemoryFile amc(amc_text.data(), amc_text.size());
      flam::reward_service::ReadAsfAmc(asf.path(), amc.path());
    }
  } catch (const flam::reward_service::MocapError&) {
  }
  return 0;
}
