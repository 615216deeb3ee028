// The writing side of the multi-process transport tests (tests/transport/transport_test.cc): one
// scenario per run, in a process of its own so that samples cross the loopback network even between
// two participants of the same vendor. Reports progress as lines on stdout ("written", "blocked",
// ..., then "done" once its readers acknowledged everything) and keeps its writers alive until the
// test has checked what it received and sends SIGTERM; exits 0 then, 2 when the scenario failed.
// (Exiting at "done" would be too early: a Cyclone writer counts a transient-local reader that
// matched moments ago as up to date until the reader's first acknack, so wait_for_acks can return
// before the historical samples went out.)
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "common/log.h"
#include "common/shutdown.h"
#include "tests/transport/test_samples.h"
#include "transport/transport.h"

namespace flam::transport::testing {
namespace {

using namespace std::chrono_literals;

constexpr auto kMatchTimeout = 60s;
constexpr auto kAckTimeout = 120s;

void Say(const std::string& line) {
  std::fputs((line + "\n").c_str(), stdout);
  std::fflush(stdout);
}

struct Failure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

template <class T>
void WaitDelivered(const Writer<T>& writer, std::string_view what) {
  if (!writer.WaitForReaders(1, kMatchTimeout))
    throw Failure(fmt::format("{}: no reader matched", what));
  if (!writer.WaitForAcknowledgments(kAckTimeout)) {
    throw Failure(fmt::format("{}: the reader did not acknowledge everything", what));
  }
}

// Says "done" and keeps the caller's writers alive until the test sends SIGTERM.
void Linger() {
  Say("done");
  if (!common::WaitForShutdown(std::chrono::minutes(10))) {
    throw Failure("nobody stopped the peer within 10 minutes");
  }
}

template <class T>
void WriteOrFail(Writer<T>& writer, T& sample, std::string_view what) {
  if (!writer.Write(sample)) throw Failure(fmt::format("{}: write hit back-pressure", what));
}

template <class T>
void WriteAsIsOrFail(Writer<T>& writer, const T& sample, std::string_view what) {
  if (!writer.WriteAsIs(sample)) throw Failure(fmt::format("{}: write hit back-pressure", what));
}

// Writers of every project topic in one participant.
struct AllWriters {
  explicit AllWriters(const std::shared_ptr<Participant>& p)
      : segments(p), labelled(p), weights(p), status(p) {}
  void WaitDeliveredAll() {
    WaitDelivered(segments, "segments");
    WaitDelivered(labelled, "labelled");
    WaitDelivered(weights, "weights");
    WaitDelivered(status, "status");
  }
  Writer<msg::TrajectorySegment> segments;
  Writer<msg::LabelledSegment> labelled;
  Writer<msg::PolicyWeights> weights;
  Writer<msg::ProcessStatus> status;
};

// One sample of every type; the test compares them field by field.
void RoundTrip(const std::shared_ptr<Participant>& p) {
  AllWriters writers(p);
  auto& [segments, labelled, weights, status] = writers;
  auto s = MakeSegment(3, 1, 5, 4, 2);
  auto l = MakeLabelled(3, 1);
  auto w = MakeWeights(1, 1000);
  auto st = MakeStatus(7);
  WriteOrFail(segments, s, "segment");
  WriteOrFail(labelled, l, "labelled");
  WriteOrFail(weights, w, "weights");
  WriteOrFail(status, st, "status");
  Say("written");
  writers.WaitDeliveredAll();
  Linger();
}

// Versions 1, 2, 3 of 20 MB weights before any reader exists; a late reader must get only 3.
void WeightsLate(const std::shared_ptr<Participant>& p) {
  Writer<msg::PolicyWeights> weights(p);
  for (uint32_t version = 1; version <= 3; ++version) {
    auto w = MakeWeights(version, kLargeWeightFloats);
    WriteOrFail(weights, w, fmt::format("weights v{}", version));
  }
  Say("written");
  WaitDelivered(weights, "weights");
  Linger();
}

// `count` full-size segments round-robin over `actors`, as fast as the writer can go, once a reader
// is matched. Back-pressure is waited out by writing the same segment again.
void Segments(const std::shared_ptr<Participant>& p, int count, int actors) {
  Writer<msg::TrajectorySegment> segments(p);
  if (!segments.WaitForReaders(1, kMatchTimeout)) throw Failure("segments: no reader matched");
  std::vector<msg::TrajectorySegment> prepared;
  prepared.reserve(static_cast<size_t>(actors));
  for (int a = 0; a < actors; ++a) prepared.push_back(MakeSegment(static_cast<uint32_t>(a), 0));
  int back_pressure = 0;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < count; ++i) {
    auto& s = prepared[static_cast<size_t>(i % actors)];
    s.header().segment_index(static_cast<uint32_t>(i / actors));
    while (!segments.Write(s)) ++back_pressure;
  }
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  Say(fmt::format("written {:.3f} {}", elapsed, back_pressure));
  WaitDelivered(segments, "segments");
  Linger();
}

// `count` small segments for each of `actors` with no reader matched: the writer must neither block
// nor fail, and keep the newest kSegmentHistory per actor for the reader that joins later.
void History(const std::shared_ptr<Participant>& p, int count, int actors) {
  Writer<msg::TrajectorySegment> segments(p);
  for (int i = 0; i < count; ++i) {
    for (int a = 0; a < actors; ++a) {
      auto s = MakeSegment(static_cast<uint32_t>(a), static_cast<uint32_t>(i), 2, 3, 2);
      WriteOrFail(segments, s, "segment without reader");
    }
  }
  Say("written");
  WaitDelivered(segments, "segments");
  Linger();
}

// Once a reader matched: `count` small segments of actor 0, then 4 of each of actors 1 ..
// `actors` - 1, all before the reader takes any ("done" once they are in its history).
void Backlog(const std::shared_ptr<Participant>& p, int count, int actors) {
  Writer<msg::TrajectorySegment> segments(p);
  if (!segments.WaitForReaders(1, kMatchTimeout)) throw Failure("backlog: no reader matched");
  for (int a = 0; a < actors; ++a) {
    for (int i = 0; i < (a == 0 ? count : 4); ++i) {
      auto s = MakeSegment(static_cast<uint32_t>(a), static_cast<uint32_t>(i), 2, 3, 2);
      WriteOrFail(segments, s, "backlog segment");
    }
  }
  Say("written");
  WaitDelivered(segments, "segments");
  Linger();
}

// Writes full-size segments for one actor to a reader that does not take: the writer must block
// (Write returns false) rather than drop. Says "blocked" at the first refusal, then keeps retrying
// until all `count` are written.
void BackPressure(const std::shared_ptr<Participant>& p, int count) {
  Writer<msg::TrajectorySegment> segments(p);
  if (!segments.WaitForReaders(1, kMatchTimeout)) throw Failure("back-pressure: no reader matched");
  auto s = MakeSegment(1, 0);
  bool blocked = false;
  for (int i = 0; i < count; ++i) {
    s.header().segment_index(static_cast<uint32_t>(i));
    while (!segments.Write(s)) {
      if (!blocked) Say(fmt::format("blocked {}", i));
      blocked = true;
    }
  }
  if (!blocked) throw Failure(fmt::format("back-pressure: {} segments never blocked", count));
  Say("written");
  WaitDelivered(segments, "segments");
  Linger();
}

// One malformed sample per rejection reason the transport checks, then a valid one, per topic.
void Malformed(const std::shared_ptr<Participant>& p) {
  AllWriters writers(p);
  auto& [segments, labelled, weights, status] = writers;
  auto good = MakeSegment(1, 0, 3, 4, 2);
  good.header().format_version(msg::kFormatVersion);

  auto version = good;
  version.header().format_version(msg::kFormatVersion + 1);
  WriteAsIsOrFail(segments, version, "format version");
  auto size = good;
  size.obs().pop_back();
  WriteAsIsOrFail(segments, size, "size mismatch");
  auto nan = good;
  nan.pose()[5] = std::nanf("");
  WriteAsIsOrFail(segments, nan, "non-finite");
  auto range = good;
  range.action()[1] = 1.5f;
  WriteAsIsOrFail(segments, range, "out of range");
  auto task = good;
  task.header().task_id("");
  WriteAsIsOrFail(segments, task, "bad field");
  WriteOrFail(segments, good, "valid segment");

  auto bad_labelled = MakeLabelled(1, 0);
  bad_labelled.header().format_version(msg::kFormatVersion);
  bad_labelled.reward()[0] = INFINITY;
  WriteAsIsOrFail(labelled, bad_labelled, "labelled non-finite");
  auto good_labelled = MakeLabelled(1, 1);
  WriteOrFail(labelled, good_labelled, "valid labelled");

  // Weights and status are keep-last 1 per instance: the malformed samples use another key so
  // that the valid one cannot replace them before the reader has seen them.
  auto bad_weights = MakeWeights(2, 100);
  bad_weights.learner_id(9);
  bad_weights.header().format_version(msg::kFormatVersion);
  bad_weights.tensor_numel()[0] += 1;
  WriteAsIsOrFail(weights, bad_weights, "weights size mismatch");
  auto good_weights = MakeWeights(3, 100);
  WriteOrFail(weights, good_weights, "valid weights");

  auto bad_status = MakeStatus(2);
  bad_status.header().format_version(msg::kFormatVersion);
  bad_status.role("robot");
  WriteAsIsOrFail(status, bad_status, "status bad role");
  auto good_status = MakeStatus(1);
  WriteOrFail(status, good_status, "valid status");

  Say("written");
  writers.WaitDeliveredAll();
  Linger();
}

// One valid sample on `topic` (segments | labelled | weights | status), for the DDS-Security tests
// (tests/transport/secure_transport_test.cc): says "unmatched" and lingers when no reader matched
// within `match_timeout`, else "done" once the reader acknowledged it.
void Publish(const std::shared_ptr<Participant>& p, std::string_view topic,
             std::chrono::seconds match_timeout) {
  const auto publish = [&](auto writer, auto sample) {
    if (!writer.WaitForReaders(1, match_timeout)) {
      Say("unmatched");
      Linger();
      return;
    }
    WriteOrFail(writer, sample, topic);
    if (!writer.WaitForAcknowledgments(kAckTimeout)) throw Failure("not acknowledged");
    Linger();
  };
  if (topic == "segments") {
    publish(Writer<msg::TrajectorySegment>(p), MakeSegment(0, 0, 5, 4, 2));
  } else if (topic == "labelled") {
    publish(Writer<msg::LabelledSegment>(p), MakeLabelled(0, 0));
  } else if (topic == "weights") {
    publish(Writer<msg::PolicyWeights>(p), MakeWeights(1, 1000));
  } else if (topic == "status") {
    publish(Writer<msg::ProcessStatus>(p), MakeStatus(0));
  } else {
    throw Failure(fmt::format("unknown topic {}", topic));
  }
}

int Main(int argc, char** argv) {
  CLI::App app("transport test peer");
  std::string dds = "fastdds";
  std::string run;
  std::string scenario;
  int count = 1000;
  int actors = 1;
  std::string discovery_server;
  app.add_option("--dds", dds)->required();
  app.add_option("--discovery-server", discovery_server);
  app.add_option("--run", run)->required();
  app.add_option("--scenario", scenario)->required();
  app.add_option("--count", count);
  app.add_option("--actors", actors);
  std::vector<std::string> sets;
  std::string topic = "segments";
  int match_timeout_s = 60;
  app.add_option("--set", sets, "transport config override (e.g. transport.security.enable=true)");
  app.add_option("--topic", topic, "publish: the topic");
  app.add_option("--match-timeout-s", match_timeout_s, "publish: seconds to wait for a reader");
  CLI11_PARSE(app, argc, argv);
  common::InitLogging("transport-peer", "warn");
  common::InstallShutdownHandlers();
  std::shared_ptr<Participant> participant;
  try {
    TransportConfig config = TestConfig(dds, run);
    config.discovery_server = discovery_server;
    ApplyTransportOverrides(config, sets);
    participant = Participant::Create(config);
    if (scenario == "roundtrip") {
      RoundTrip(participant);
    } else if (scenario == "weights_late") {
      WeightsLate(participant);
    } else if (scenario == "segments") {
      Segments(participant, count, actors);
    } else if (scenario == "history") {
      History(participant, count, actors);
    } else if (scenario == "backlog") {
      Backlog(participant, count, actors);
    } else if (scenario == "backpressure") {
      BackPressure(participant, count);
    } else if (scenario == "malformed") {
      Malformed(participant);
    } else if (scenario == "publish") {
      Publish(participant, topic, std::chrono::seconds(match_timeout_s));
    } else {
      throw Failure("unknown scenario " + scenario);
    }
  } catch (const std::exception& e) {
    spdlog::error("{}: {}", scenario, e.what());
    // Fast DDS logs its own errors to stdout from a thread of its own, so this line may land in
    // the middle of one of them: it starts on a line of its own, so that the test still sees it.
    Say(fmt::format("\nerror {}", e.what()));
    return 2;
  }
  return 0;
}

}  // namespace
}  // namespace flam::transport::testing

int main(int argc, char** argv) { return flam::transport::testing::Main(argc, argv); }
