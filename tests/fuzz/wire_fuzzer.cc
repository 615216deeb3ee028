// Hostile DDS samples: the first byte picks the wire type, the rest is its serialized sample (CDR
// encapsulation + XCDR1) as a reader receives it. The bytes go through the deserialization every
// reader uses (Fast CDR into the message class, transport/cyclone/convert.h) and then through
// the transport's validation (transport/validation.h). Neither may crash, hang or allocate
// beyond the input's size; a sample that deserializes and validates is re-serialized and must read
// back equal.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "tests/transport/test_samples.h"
#include "transport/cyclone/convert.h"
#include "transport/validation.h"

namespace {

using namespace flam;

template <class T>
void Check(std::span<const char> cdr) {
  T sample;
  if (transport::cyclone::FromCdr(cdr, sample)) return;  // does not deserialize: rejected
  if (transport::Validate(sample)) return;               // rejected with a reason
  // Accepted: it must round-trip.
  const std::vector<char> again_cdr = transport::testing::SerializeCdr(sample);
  T again;
  if (transport::cyclone::FromCdr(again_cdr, again) || !(again == sample)) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const std::span<const char> cdr(reinterpret_cast<const char*>(data) + 1, size - 1);
  switch (data[0] % 4) {
    case 0:
      Check<msg::TrajectorySegment>(cdr);
      break;
    case 1:
      Check<msg::LabelledSegment>(cdr);
      break;
    case 2:
      Check<msg::PolicyWeights>(cdr);
      break;
    default:
      Check<msg::ProcessStatus>(cdr);
      break;
  }
  return 0;
}
