// The project's topics and their QoS, in one place (docs/architecture.md §3; their QoS:
// docs/transport.md §10).
#pragma once

#include <chrono>
#include <string>
#include <string_view>

#include "idl/messages.h"

namespace flam::transport {

inline constexpr std::string_view kSegmentsTopic = "flam/segments";
inline constexpr std::string_view kLabelledTopic = "flam/labelled";
inline constexpr std::string_view kWeightsTopic = "flam/weights";
inline constexpr std::string_view kStatusTopic = "flam/status";

// Instances (key values: actors, processes) one writer or reader holds at most.
inline constexpr int kMaxInstances = 256;

enum class Reliability { kReliable, kBestEffort };
enum class Durability { kVolatile, kTransientLocal };
enum class History { kKeepLast, kKeepAll };

// QoS of one topic, applied identically on both vendors.
struct TopicSpec {
  std::string name;
  Reliability reliability = Reliability::kReliable;
  Durability durability = Durability::kVolatile;
  History writer_history = History::kKeepLast;
  int writer_depth = 1;  // keep-last depth, or keep-all resource limit per instance
  History reader_history = History::kKeepLast;
  int reader_depth = 1;
  std::chrono::milliseconds max_blocking_time{100};  // reliable write() back-pressure bound
  int max_instances = kMaxInstances;  // keys (actors, processes) one endpoint holds at most
};

// Segments and labelled segments: one instance per actor. The writer keeps the newest
// kSegmentHistory segments per actor for a reader that (re)joins late, and applies back-pressure
// instead of dropping while a reader is matched (topics.cc has the measured behaviour). The history
// bound is what a restarted reward service (or learner) recovers: 64 x 150 KB ~ 10 MB per actor.
inline constexpr int kSegmentHistory = 64;
// What a segments or labelled reader holds untaken per actor before it refuses more: twice the
// writer's history. A Cyclone DDS 0.10 reader whose keep-all history is full stalls its receive
// thread for 10 ms on each refused sample, and 64 segments are ~4 ms of a fast writer's output,
// less than one scheduling slice of a taking thread on a loaded host (docs/transport.md §6).
// A reader that falls behind holds up to 128 x 150 KB ~ 19 MB per actor.
inline constexpr int kSegmentReaderHistory = 2 * kSegmentHistory;

TopicSpec SegmentsTopic();
TopicSpec LabelledTopic();
TopicSpec WeightsTopic();
TopicSpec StatusTopic();

template <class T>
TopicSpec DefaultTopic();
template <>
inline TopicSpec DefaultTopic<msg::TrajectorySegment>() {
  return SegmentsTopic();
}
template <>
inline TopicSpec DefaultTopic<msg::LabelledSegment>() {
  return LabelledTopic();
}
template <>
inline TopicSpec DefaultTopic<msg::PolicyWeights>() {
  return WeightsTopic();
}
template <>
inline TopicSpec DefaultTopic<msg::ProcessStatus>() {
  return StatusTopic();
}

}  // namespace flam::transport
