#include "transport/cyclone/convert.h"

#include <gtest/gtest.h>

#include "tests/transport/test_samples.h"

namespace flam::transport::cyclone {
namespace {

using testing::MakeLabelled;
using testing::MakeSegment;
using testing::MakeStatus;
using testing::MakeWeights;

template <class T>
T RoundTrip(const T& in) {
  const auto bytes = testing::SerializeCdr(in);
  T out;
  const auto error = FromCdr(std::span<const char>(bytes), out);
  EXPECT_FALSE(error) << *error;
  return out;
}

TEST(ConvertTest, EveryMessageTypeDeserializesFromItsCdr) {
  const auto segment = MakeSegment(2, 5, 3, 4, 2);
  EXPECT_TRUE(RoundTrip(segment) == segment);
  const auto labelled = MakeLabelled(2, 5);
  EXPECT_TRUE(RoundTrip(labelled) == labelled);
  const auto weights = MakeWeights(4, 100);
  EXPECT_TRUE(RoundTrip(weights) == weights);
  const auto status = MakeStatus(9);
  EXPECT_TRUE(RoundTrip(status) == status);
}

TEST(ConvertTest, TruncatedOrEmptyCdrIsAnErrorNotACrash) {
  const auto bytes = testing::SerializeCdr(MakeSegment(2, 5, 3, 4, 2));
  for (size_t keep : {size_t{0}, size_t{3}, size_t{4}, bytes.size() / 2, bytes.size() - 1}) {
    msg::TrajectorySegment out;
    const auto error = FromCdr(std::span<const char>(bytes.data(), keep), out);
    ASSERT_TRUE(error) << "kept " << keep << " of " << bytes.size() << " bytes";
    EXPECT_NE(error->find("does not deserialize"), std::string::npos) << *error;
  }
}

TEST(ConvertTest, AViewSharesTheSequenceBuffersInsteadOfCopying) {
  const auto segment = MakeSegment(1, 0);
  flam_msg_TrajectorySegment c{};
  ViewScratch scratch;
  ToC(segment, c, scratch);
  EXPECT_EQ(c.obs._buffer, segment.obs().data());
  EXPECT_EQ(c.obs._length, segment.obs().size());
  EXPECT_FALSE(c.obs._release);
  EXPECT_EQ(c.pose._buffer, segment.pose().data());
  const auto weights = MakeWeights(1, 1000);
  flam_msg_PolicyWeights cw{};
  ToC(weights, cw, scratch);
  EXPECT_EQ(cw.data._buffer, weights.data().data());
  EXPECT_EQ(cw.model_spec, weights.model_spec().c_str());
}

TEST(ConvertTest, BoundedStringsFillTheirArraysExactly) {
  auto segment = MakeSegment(1, 0, 1, 1, 1);
  const std::string longest(64, 'x');  // string<64>
  segment.header().task_id(longest);
  flam_msg_TrajectorySegment c{};
  ViewScratch scratch;
  ToC(segment, c, scratch);
  EXPECT_EQ(std::string(c.header.task_id), longest);
  EXPECT_EQ(RoundTrip(segment).header().task_id().to_string(), longest);
}

TEST(ConvertTest, EmptySequencesStayEmpty) {
  auto weights = MakeWeights(1, 0);
  weights.tensor_numel().clear();
  const auto back = RoundTrip(weights);
  EXPECT_TRUE(back.data().empty());
  EXPECT_TRUE(back.tensor_numel().empty());
}

}  // namespace
}  // namespace flam::transport::cyclone
