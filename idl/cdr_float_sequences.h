// Reading a sequence<float> without zero-filling it first (docs/transport.md §1).
//
// Fast CDR 1.0 deserializes a std::vector<T> as resize(n) (which value-initializes, a memset of the
// whole array into memory that is overwritten at once) followed by a copy. Every large array of
// every sample (observations, actions, rewards, poses, weights) is a sequence<float>: a 150 KB
// segment took 4.1 us to deserialize with the memset, 3.4 us without. This explicit specialization
// copies the elements straight into the vector instead; it is force-included into the generated
// message code (idl/CMakeLists.txt), the only place that deserializes these types, for both
// vendors' readers.
//
// It does what the generic template does (same alignment, bounds check and error, same state after
// an error, byte swapping when the sample's endianness differs), so the wire format and the checks
// are unchanged; tests/idl/cdr_float_sequences_test.cc reads both byte orders from buffers at every
// alignment and at every truncation.
#pragma once

#include <fastcdr/Cdr.h>
#include <fastcdr/config.h>
#include <fastcdr/exceptions/NotEnoughMemoryException.h>

#include <cstdint>
#include <vector>

#if !defined(FASTCDR_VERSION_MAJOR) || FASTCDR_VERSION_MAJOR != 1
#error \
    "idl/cdr_float_sequences.h follows Fast CDR 1.x's Cdr internals; check it against this version"
#endif

namespace eprosima::fastcdr {

template <>
inline Cdr& Cdr::deserialize<float>(std::vector<float>& vector_t) {
  uint32_t length = 0;
  state before(*this);
  *this >> length;
  if (length == 0) {
    vector_t.clear();
    return *this;
  }
  const size_t align = alignment(sizeof(float));
  const size_t bytes = static_cast<size_t>(length) * sizeof(float);
  const size_t left = static_cast<size_t>(m_lastPosition - m_currentPosition);
  if (left < align || left - align < bytes) {
    setState(before);
    throw exception::NotEnoughMemoryException(
        exception::NotEnoughMemoryException::NOT_ENOUGH_MEMORY_MESSAGE_DEFAULT);
  }
  makeAlign(align);
  const char* from = &m_currentPosition;
  if (m_swapBytes || reinterpret_cast<uintptr_t>(from) % alignof(float) != 0) {
    // Other endianness or a misaligned buffer: the generic path (resize, then swap or copy).
    vector_t.resize(length);
    try {
      return deserializeArray(vector_t.data(), vector_t.size());
    } catch (exception::Exception& ex) {
      setState(before);
      ex.raise();
    }
    return *this;
  }
  const auto* first = reinterpret_cast<const float*>(from);
  vector_t.assign(first, first + length);
  m_currentPosition += bytes;
  m_lastDataSize = sizeof(float);
  return *this;
}

}  // namespace eprosima::fastcdr
