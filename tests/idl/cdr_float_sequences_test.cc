// The generated message classes read sequence<float> through idl/cdr_float_sequences.h: the same
// values, errors and stream position as Fast CDR's generic sequence reader, in either byte order
// and from a buffer at any address.
//
// The header comes first: this file reads sequences itself, and the specialization must precede
// every use.
#include "idl/cdr_float_sequences.h"

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastcdr/exceptions/Exception.h>
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <vector>

#include "idl/messages.h"

namespace flam::msg {
namespace {

using eprosima::fastcdr::Cdr;
using eprosima::fastcdr::FastBuffer;

TrajectorySegment Sample() {
  TrajectorySegment s;
  s.n_steps(3);
  s.obs_dim(5);
  std::vector<float> obs(20);
  for (size_t i = 0; i < obs.size(); ++i) obs[i] = 0.25f * static_cast<float>(i) - 2.0f;
  obs[7] = std::numeric_limits<float>::quiet_NaN();  // values are copied, not checked, here
  obs[8] = -0.0f;
  s.obs(obs);
  s.action({0.5f, -1.0f, 1.0f});
  s.task_reward({});  // an empty sequence between two full ones
  s.pose({1.0f, 2.0f, 3.0f, 4.0f, 5.0f, 6.0f, 7.0f});
  return s;
}

// `s` serialized in `endianness`, with its encapsulation, starting `offset` bytes into the result.
std::vector<char> Serialize(const TrajectorySegment& s, Cdr::Endianness endianness, size_t offset) {
  std::vector<char> bytes(offset + TrajectorySegment::getCdrSerializedSize(s) + 4);
  FastBuffer buffer(bytes.data() + offset, bytes.size() - offset);
  Cdr cdr(buffer, endianness, Cdr::DDS_CDR);
  cdr.serialize_encapsulation();
  s.serialize(cdr);
  bytes.resize(offset + cdr.getSerializedDataLength());
  return bytes;
}

TrajectorySegment Deserialize(std::vector<char>& bytes, size_t offset, size_t length) {
  FastBuffer buffer(bytes.data() + offset, length);
  Cdr cdr(buffer, Cdr::DEFAULT_ENDIAN, Cdr::DDS_CDR);
  cdr.read_encapsulation();
  TrajectorySegment out;
  out.deserialize(cdr);
  EXPECT_EQ(cdr.getSerializedDataLength(), length);  // every byte read, none beyond
  return out;
}

void ExpectSameFloats(const std::vector<float>& got, const std::vector<float>& want) {
  ASSERT_EQ(got.size(), want.size());
  EXPECT_EQ(std::memcmp(got.data(), want.data(), want.size() * sizeof(float)), 0);
}

void ExpectSame(const TrajectorySegment& got, const TrajectorySegment& want) {
  EXPECT_EQ(got.n_steps(), want.n_steps());
  EXPECT_EQ(got.obs_dim(), want.obs_dim());
  ExpectSameFloats(got.obs(), want.obs());
  ExpectSameFloats(got.action(), want.action());
  ExpectSameFloats(got.task_reward(), want.task_reward());
  ExpectSameFloats(got.pose(), want.pose());
  EXPECT_EQ(got.last_in_episode(), want.last_in_episode());
}

TEST(CdrFloatSequencesTest, ReadsBothByteOrdersFromAlignedAndMisalignedBuffers) {
  const TrajectorySegment want = Sample();
  for (auto endianness : {Cdr::LITTLE_ENDIANNESS, Cdr::BIG_ENDIANNESS}) {
    for (size_t offset : {0, 1, 2, 3}) {
      SCOPED_TRACE(::testing::Message() << "big endian " << (endianness == Cdr::BIG_ENDIANNESS)
                                        << ", offset " << offset);
      auto bytes = Serialize(want, endianness, offset);
      ExpectSame(Deserialize(bytes, offset, bytes.size() - offset), want);
    }
  }
}

TEST(CdrFloatSequencesTest, ATruncatedSampleThrowsAtEveryLength) {
  const TrajectorySegment want = Sample();
  auto bytes = Serialize(want, Cdr::DEFAULT_ENDIAN, 0);
  for (size_t length = 4; length < bytes.size(); ++length) {
    FastBuffer buffer(bytes.data(), length);
    Cdr cdr(buffer, Cdr::DEFAULT_ENDIAN, Cdr::DDS_CDR);
    cdr.read_encapsulation();
    TrajectorySegment out;
    EXPECT_THROW(out.deserialize(cdr), eprosima::fastcdr::exception::Exception)
        << "length " << length << " of " << bytes.size();
  }
}

TEST(CdrFloatSequencesTest, ALengthBeyondTheBufferLeavesTheStreamWhereItWas) {
  // A sequence<float> whose length field claims more than the buffer holds.
  std::vector<char> bytes(64);
  FastBuffer out_buffer(bytes.data(), bytes.size());
  Cdr writer(out_buffer, Cdr::DEFAULT_ENDIAN, Cdr::DDS_CDR);
  writer << uint32_t{1'000'000} << 1.0f << 2.0f;

  FastBuffer buffer(bytes.data(), bytes.size());
  Cdr reader(buffer, Cdr::DEFAULT_ENDIAN, Cdr::DDS_CDR);
  std::vector<float> values = {9.0f};
  EXPECT_THROW(reader >> values, eprosima::fastcdr::exception::Exception);
  EXPECT_EQ(reader.getSerializedDataLength(), 0u);
  uint32_t length = 0;
  reader >> length;  // the stream still starts at the length field
  EXPECT_EQ(length, 1'000'000u);
}

TEST(CdrFloatSequencesTest, ReplacesWhatTheVectorHeld) {
  std::vector<char> bytes(64);
  FastBuffer out_buffer(bytes.data(), bytes.size());
  Cdr writer(out_buffer, Cdr::DEFAULT_ENDIAN, Cdr::DDS_CDR);
  writer << std::vector<float>{1.5f, -2.5f} << std::vector<float>{};

  FastBuffer buffer(bytes.data(), bytes.size());
  Cdr reader(buffer, Cdr::DEFAULT_ENDIAN, Cdr::DDS_CDR);
  std::vector<float> first = {7.0f, 8.0f, 9.0f, 10.0f};
  std::vector<float> second = {7.0f};
  reader >> first >> second;
  EXPECT_EQ(first, (std::vector<float>{1.5f, -2.5f}));
  EXPECT_TRUE(second.empty());
  EXPECT_EQ(reader.getSerializedDataLength(), writer.getSerializedDataLength());
}

}  // namespace
}  // namespace flam::msg
