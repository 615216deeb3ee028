#include "transport/topics.h"

#include <gtest/gtest.h>

namespace flam::transport {
namespace {

// The QoS contract the components rely on (docs/transport.md §10). Behaviour behind it is
// exercised end to end in transport_test.cc.
TEST(TopicsTest, SegmentsKeepTheNewestHistoryPerActorAndNeverDropWhileMatched) {
  const TopicSpec spec = SegmentsTopic();
  EXPECT_EQ(spec.name, "flam/segments");
  EXPECT_EQ(spec.reliability, Reliability::kReliable);
  EXPECT_EQ(spec.durability, Durability::kTransientLocal);
  EXPECT_EQ(spec.writer_history, History::kKeepAll);
  EXPECT_EQ(spec.writer_depth, kSegmentHistory);
  EXPECT_EQ(spec.reader_history, History::kKeepAll);
  EXPECT_EQ(spec.reader_depth, kSegmentReaderHistory);
  EXPECT_GE(kSegmentReaderHistory, kSegmentHistory);  // a reader never refuses what a writer keeps
  EXPECT_GE(kSegmentHistory, 16);  // the first design's N >= 16, docs/transport.md §10
}

TEST(TopicsTest, LabelledSegmentsHaveTheSegmentsContract) {
  const TopicSpec spec = LabelledTopic();
  EXPECT_EQ(spec.name, "flam/labelled");
  EXPECT_EQ(spec.reliability, Reliability::kReliable);
  EXPECT_EQ(spec.writer_history, History::kKeepAll);
  EXPECT_EQ(spec.reader_history, History::kKeepAll);
}

TEST(TopicsTest, WeightsGiveALateReaderOnlyTheNewest) {
  const TopicSpec spec = WeightsTopic();
  EXPECT_EQ(spec.name, "flam/weights");
  EXPECT_EQ(spec.reliability, Reliability::kReliable);
  EXPECT_EQ(spec.durability, Durability::kTransientLocal);
  EXPECT_EQ(spec.writer_history, History::kKeepLast);
  EXPECT_EQ(spec.writer_depth, 1);
  EXPECT_EQ(spec.reader_history, History::kKeepLast);
  EXPECT_EQ(spec.reader_depth, 1);
}

TEST(TopicsTest, StatusKeepsTheLastSamplePerProcess) {
  const TopicSpec spec = StatusTopic();
  EXPECT_EQ(spec.name, "flam/status");
  EXPECT_EQ(spec.writer_history, History::kKeepLast);
  EXPECT_EQ(spec.writer_depth, 1);
  EXPECT_EQ(spec.reader_depth, 1);
}

TEST(TopicsTest, EachMessageTypeDefaultsToItsTopic) {
  EXPECT_EQ(DefaultTopic<msg::TrajectorySegment>().name, kSegmentsTopic);
  EXPECT_EQ(DefaultTopic<msg::LabelledSegment>().name, kLabelledTopic);
  EXPECT_EQ(DefaultTopic<msg::PolicyWeights>().name, kWeightsTopic);
  EXPECT_EQ(DefaultTopic<msg::ProcessStatus>().name, kStatusTopic);
}

}  // namespace
}  // namespace flam::transport
