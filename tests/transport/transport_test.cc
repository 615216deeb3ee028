// Multi-process transport tests on loopback: a peer process (tests/transport/transport_peer.cc)
// writes, this process reads, for every writer -> reader vendor pair. Each test runs in a partition
// (run name) of its own on the tests' domain.
#include "transport/transport.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <map>
#include <numeric>
#include <thread>

#include "common/child_process.h"
#include "common/config.h"
#include "common/shutdown.h"
#include "tests/transport/test_samples.h"

namespace flam::transport {
namespace {

using namespace std::chrono_literals;
using common::ChildProcess;
using testing::MakeLabelled;
using testing::MakeSegment;
using testing::MakeStatus;
using testing::MakeWeights;

// Generous: the suite runs under ctest -j2 on a loaded 2-core machine.
constexpr auto kPeerStart = 60s;
constexpr auto kDelivery = 60s;

// Readers of every project topic in one participant (the peer's multi-topic scenarios wait for a
// reader on each).
struct AllReaders {
  explicit AllReaders(const std::shared_ptr<Participant>& p)
      : segments(p), labelled(p), weights(p), status(p) {}
  Reader<msg::TrajectorySegment> segments;
  Reader<msg::LabelledSegment> labelled;
  Reader<msg::PolicyWeights> weights;
  Reader<msg::ProcessStatus> status;
};

struct VendorPair {
  const char* writer;
  const char* reader;
};

void PrintTo(const VendorPair& pair, std::ostream* os) {
  *os << pair.writer << " -> " << pair.reader;
}

std::string PairName(const ::testing::TestParamInfo<VendorPair>& info) {
  const auto name = [](std::string_view v) {
    return v == "fastdds" ? "FastDds" : v == "fastdds+shm" ? "FastDdsShm" : "Cyclone";
  };
  return std::string(name(info.param.writer)) + "To" + name(info.param.reader);
}

class TransportTest : public ::testing::TestWithParam<VendorPair> {
 protected:
  void SetUp() override {
    common::ResetShutdownForTesting();
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    run_ = testing::UniqueRunName(std::string(info->name()));
  }

  std::unique_ptr<ChildProcess> StartPeer(std::string_view scenario,
                                          std::vector<std::string> extra = {}) {
    std::vector<std::string> argv = {
        FLAM_TRANSPORT_PEER,  "--dds", GetParam().writer, "--run", run_, "--scenario",
        std::string(scenario)};
    argv.insert(argv.end(), extra.begin(), extra.end());
    return std::make_unique<ChildProcess>(argv);
  }

  std::shared_ptr<Participant> ReaderParticipant(const std::string& run = "") {
    return Participant::Create(testing::TestConfig(GetParam().reader, run.empty() ? run_ : run));
  }

  // Takes until `n` samples arrived or the deadline passed.
  template <class T>
  std::vector<T> TakeN(Reader<T>& reader, size_t n, std::chrono::milliseconds timeout = kDelivery) {
    std::vector<T> got;
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (got.size() < n && std::chrono::steady_clock::now() < deadline) {
      reader.Take(got, std::chrono::duration_cast<std::chrono::milliseconds>(
                           deadline - std::chrono::steady_clock::now()));
    }
    return got;
  }

  // The peer got every acknowledgment it waited for ("done"), then exits 0 on SIGTERM.
  static void ExpectPeerSucceeded(ChildProcess& peer) {
    EXPECT_TRUE(peer.WaitForLine("done", kDelivery)) << "the peer failed (its log is above)";
    const auto status = peer.Terminate(kDelivery);
    ASSERT_TRUE(status.has_value()) << "the peer did not stop";
    EXPECT_EQ(*status, 0) << "the peer failed (its log is above)";
  }

  std::string run_;
};

// Reports the first differing element instead of printing whole sequences.
template <class A>
void ExpectSameSequence(std::string_view field, const std::vector<A>& got,
                        const std::vector<A>& want) {
  ASSERT_EQ(got.size(), want.size()) << field << " length";
  for (size_t i = 0; i < want.size(); ++i) {
    if (!(got[i] == want[i])) {
      ADD_FAILURE() << field << "[" << i << "] is " << +got[i] << ", expected " << +want[i];
      return;
    }
  }
}

// Every header field but send_time_ns, which is the writer's clock.
void ExpectSameHeader(const msg::SampleHeader& got, const msg::SampleHeader& want, uint64_t seq) {
  EXPECT_EQ(got.format_version(), msg::kFormatVersion);
  EXPECT_EQ(got.seq(), seq);
  EXPECT_GT(got.send_time_ns(), 1'600'000'000'000'000'000ull) << "send time not stamped";
  EXPECT_EQ(got.episode_id(), want.episode_id());
  EXPECT_EQ(got.segment_index(), want.segment_index());
  EXPECT_EQ(got.first_step(), want.first_step());
  EXPECT_EQ(got.policy_version(), want.policy_version());
  EXPECT_EQ(got.seed(), want.seed());
  EXPECT_STREQ(got.task_id().c_str(), want.task_id().c_str());
}

void ExpectSameSegment(const msg::TrajectorySegment& got, const msg::TrajectorySegment& want) {
  EXPECT_EQ(got.actor_id(), want.actor_id());
  ExpectSameHeader(got.header(), want.header(), 1);
  EXPECT_EQ(got.env_index(), want.env_index());
  EXPECT_EQ(got.n_steps(), want.n_steps());
  EXPECT_EQ(got.obs_dim(), want.obs_dim());
  EXPECT_EQ(got.action_dim(), want.action_dim());
  EXPECT_EQ(got.pose_dim(), want.pose_dim());
  EXPECT_EQ(got.last_in_episode(), want.last_in_episode());
  EXPECT_EQ(got.terminated(), want.terminated());
  EXPECT_EQ(got.truncated(), want.truncated());
  EXPECT_EQ(got.eval(), want.eval());
  ExpectSameSequence("obs", got.obs(), want.obs());
  ExpectSameSequence("action", got.action(), want.action());
  ExpectSameSequence("task_reward", got.task_reward(), want.task_reward());
  ExpectSameSequence("pose", got.pose(), want.pose());
}

void ExpectSameLabelled(const msg::LabelledSegment& got, const msg::LabelledSegment& want) {
  EXPECT_EQ(got.actor_id(), want.actor_id());
  ExpectSameHeader(got.header(), want.header(), 1);
  EXPECT_EQ(got.segment_send_time_ns(), want.segment_send_time_ns());
  EXPECT_EQ(got.env_index(), want.env_index());
  EXPECT_EQ(got.n_steps(), want.n_steps());
  EXPECT_EQ(got.obs_dim(), want.obs_dim());
  EXPECT_EQ(got.action_dim(), want.action_dim());
  EXPECT_EQ(got.last_in_episode(), want.last_in_episode());
  EXPECT_EQ(got.terminated(), want.terminated());
  EXPECT_EQ(got.truncated(), want.truncated());
  EXPECT_EQ(got.eval(), want.eval());
  EXPECT_EQ(got.lambda(), want.lambda());
  EXPECT_EQ(got.expected_return(), want.expected_return());
  EXPECT_EQ(got.max_episode_length(), want.max_episode_length());
  EXPECT_STREQ(got.prior_version().c_str(), want.prior_version().c_str());
  ExpectSameSequence("obs", got.obs(), want.obs());
  ExpectSameSequence("action", got.action(), want.action());
  ExpectSameSequence("task_reward", got.task_reward(), want.task_reward());
  ExpectSameSequence("stab_reward", got.stab_reward(), want.stab_reward());
  ExpectSameSequence("reward", got.reward(), want.reward());
  ExpectSameSequence("similar_joints", got.similar_joints(), want.similar_joints());
}

void ExpectSameWeights(const msg::PolicyWeights& got, const msg::PolicyWeights& want) {
  EXPECT_EQ(got.learner_id(), want.learner_id());
  ExpectSameHeader(got.header(), want.header(), got.header().seq());
  EXPECT_EQ(got.learner_updates(), want.learner_updates());
  EXPECT_EQ(got.learner_env_steps(), want.learner_env_steps());
  EXPECT_EQ(got.act_randomly(), want.act_randomly());
  EXPECT_EQ(got.model_spec(), want.model_spec());
  ExpectSameSequence("tensor_numel", got.tensor_numel(), want.tensor_numel());
  ExpectSameSequence("data", got.data(), want.data());
}

void ExpectSameStatus(const msg::ProcessStatus& got, const msg::ProcessStatus& want) {
  EXPECT_STREQ(got.role().c_str(), want.role().c_str());
  EXPECT_EQ(got.process_id(), want.process_id());
  ExpectSameHeader(got.header(), want.header(), 1);
  EXPECT_STREQ(got.host().c_str(), want.host().c_str());
  EXPECT_EQ(got.pid(), want.pid());
  EXPECT_STREQ(got.state().c_str(), want.state().c_str());
  EXPECT_EQ(got.weights_version(), want.weights_version());
  ASSERT_EQ(got.metrics().size(), want.metrics().size());
  for (size_t i = 0; i < want.metrics().size(); ++i) {
    EXPECT_STREQ(got.metrics()[i].name().c_str(), want.metrics()[i].name().c_str());
    EXPECT_EQ(got.metrics()[i].value(), want.metrics()[i].value());
  }
  ExpectSameSequence("recent_returns", got.recent_returns(), want.recent_returns());
}

TEST_P(TransportTest, EveryMessageTypeRoundTripsFieldByField) {
  auto peer = StartPeer("roundtrip");
  AllReaders readers(ReaderParticipant());
  const auto got_segments = TakeN(readers.segments, 1);
  const auto got_labelled = TakeN(readers.labelled, 1);
  const auto got_weights = TakeN(readers.weights, 1);
  const auto got_status = TakeN(readers.status, 1);
  ASSERT_EQ(got_segments.size(), 1u);
  ASSERT_EQ(got_labelled.size(), 1u);
  ASSERT_EQ(got_weights.size(), 1u);
  ASSERT_EQ(got_status.size(), 1u);
  ExpectSameSegment(got_segments[0], MakeSegment(3, 1, 5, 4, 2));
  ExpectSameLabelled(got_labelled[0], MakeLabelled(3, 1));
  ExpectSameWeights(got_weights[0], MakeWeights(1, 1000));
  EXPECT_EQ(got_weights[0].header().seq(), 1u);
  ExpectSameStatus(got_status[0], MakeStatus(7));
  EXPECT_EQ(readers.segments.Rejections().Total(), 0u);
  ExpectPeerSucceeded(*peer);
}

// The late-joiner scenario of docs/transport.md §10: versions 1..3 of 20 MB weights are written,
// the reader joins 3 s later and gets exactly version 3.
TEST_P(TransportTest, LateReaderGetsOnlyTheNewestLargeWeights) {
  auto peer = StartPeer("weights_late");
  ASSERT_TRUE(peer->WaitForLine("written", kPeerStart)) << "the peer never wrote the weights";
  std::this_thread::sleep_for(3s);  // the scenario's join delay, not a wait for a condition

  auto participant = ReaderParticipant();
  Reader<msg::PolicyWeights> weights(participant);
  auto got = TakeN(weights, 1);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].header().policy_version(), 3u);
  EXPECT_EQ(got[0].header().seq(), 3u);
  ExpectSameWeights(got[0], MakeWeights(3, testing::kLargeWeightFloats));
  ExpectPeerSucceeded(*peer);
  // Nothing older arrives after the newest.
  EXPECT_EQ(weights.Take(got, 500ms), 0u);
}

TEST_P(TransportTest, ThousandFullSizeSegmentsArriveCompleteAndInOrder) {
  constexpr int kCount = 1000;
  constexpr int kActors = 2;
  auto participant = ReaderParticipant();
  Reader<msg::TrajectorySegment> reader(participant);
  auto peer = StartPeer("segments",
                        {"--count", std::to_string(kCount), "--actors", std::to_string(kActors)});
  const auto got = TakeN(reader, kCount, 120s);
  ASSERT_EQ(got.size(), static_cast<size_t>(kCount));
  std::map<uint32_t, uint64_t> last_seq;
  std::map<uint32_t, uint32_t> next_index;
  for (const auto& s : got) {
    const uint32_t actor = s.actor_id();
    ASSERT_LT(actor, static_cast<uint32_t>(kActors));
    // One writer: seq counts every sample, so per actor it grows by kActors.
    if (last_seq.count(actor)) {
      ASSERT_EQ(s.header().seq(), last_seq[actor] + kActors);
    }
    last_seq[actor] = s.header().seq();
    ASSERT_EQ(s.header().segment_index(), next_index[actor]++) << "actor " << actor;
    ASSERT_EQ(s.obs().size(), size_t{testing::kSegmentSteps + 1} * testing::kSegmentObsDim);
    ASSERT_EQ(s.obs().back(), testing::SegmentObsValue(actor, 0, s.obs().size() - 1));
  }
  EXPECT_EQ(next_index[0], kCount / kActors);
  EXPECT_EQ(next_index[1], kCount / kActors);
  EXPECT_EQ(reader.Rejections().Total(), 0u);
  const auto written = peer->WaitForLine("written", kDelivery);
  ASSERT_TRUE(written);
  RecordProperty("writer", *written);  // "written <seconds> <back-pressure retries>"
  ExpectPeerSucceeded(*peer);
}

// A restarted reader recovers the newest kSegmentHistory segments per actor that were written while
// no reader existed; the writer neither blocked nor failed meanwhile.
TEST_P(TransportTest, ReaderJoiningLateRecoversTheNewestSegmentsPerActor) {
  constexpr int kPerActor = 100;
  auto peer = StartPeer("history", {"--count", std::to_string(kPerActor), "--actors", "2"});
  ASSERT_TRUE(peer->WaitForLine("written", kPeerStart));
  auto participant = ReaderParticipant();
  Reader<msg::TrajectorySegment> reader(participant);
  auto got = TakeN(reader, 2 * kSegmentHistory);
  ASSERT_EQ(got.size(), size_t{2 * kSegmentHistory});
  std::map<uint32_t, std::vector<uint32_t>> indices;
  for (const auto& s : got) indices[s.actor_id()].push_back(s.header().segment_index());
  for (uint32_t actor : {0u, 1u}) {
    std::vector<uint32_t> want;
    for (uint32_t i = kPerActor - kSegmentHistory; i < kPerActor; ++i) want.push_back(i);
    EXPECT_EQ(indices[actor], want) << "actor " << actor;
  }
  ExpectPeerSucceeded(*peer);
  EXPECT_EQ(reader.Take(got, 500ms), 0u) << "more than kSegmentHistory per actor were kept";
}

// One writer's backlog does not hold back the others: a reader serves the instances (actors) that
// hold data in turn, one sample each (docs/transport.md §7). Actor 0 queued 60 segments before
// actors 1-3 queued 4 each; a take of 8 holds 2 of each actor, and every actor's segments still
// arrive in order. (Both vendors' own take served the first actor's whole backlog first.)
TEST_P(TransportTest, ReaderServesTheActorsInTurnWhateverOneHasQueued) {
  constexpr size_t kBacklog = 60, kActors = 4, kFew = 4;
  auto participant = ReaderParticipant();
  Reader<msg::TrajectorySegment> reader(participant);
  auto peer = StartPeer("backlog",
                        {"--count", std::to_string(kBacklog), "--actors", std::to_string(kActors)});
  ASSERT_TRUE(peer->WaitForLine("done", 120s)) << "the peer failed (its log is above)";
  std::vector<msg::TrajectorySegment> got;
  ASSERT_EQ(reader.Take(got, kDelivery, 2 * kActors), 2 * kActors);
  std::map<uint32_t, int> first_take;
  for (const auto& s : got) ++first_take[s.actor_id()];
  for (uint32_t a = 0; a < kActors; ++a) EXPECT_EQ(first_take[a], 2) << "actor " << a;
  auto rest = TakeN(reader, kBacklog + (kActors - 1) * kFew - got.size());
  got.insert(got.end(), std::make_move_iterator(rest.begin()), std::make_move_iterator(rest.end()));
  std::map<uint32_t, std::vector<uint32_t>> indices;
  for (const auto& s : got) indices[s.actor_id()].push_back(s.header().segment_index());
  for (uint32_t a = 0; a < kActors; ++a) {
    std::vector<uint32_t> want(a == 0 ? kBacklog : kFew);
    std::iota(want.begin(), want.end(), 0u);
    EXPECT_EQ(indices[a], want) << "actor " << a;
  }
  const auto status = peer->Terminate(kDelivery);
  ASSERT_TRUE(status.has_value()) << "the peer did not stop";
  EXPECT_EQ(*status, 0) << "the peer failed (its log is above)";
}

// A reader that does not take makes the writer wait (Write returns false) instead of losing
// segments; once it takes, every segment arrives in order.
TEST_P(TransportTest, SlowReaderGetsBackPressureNotLoss) {
  constexpr int kCount = 1500;
  auto participant = ReaderParticipant();
  Reader<msg::TrajectorySegment> reader(participant);
  auto peer = StartPeer("backpressure", {"--count", std::to_string(kCount)});
  const auto blocked = peer->WaitForLine("blocked", 120s);
  ASSERT_TRUE(blocked) << "the writer never felt back-pressure";
  RecordProperty("blocked_after", *blocked);
  const auto got = TakeN(reader, kCount, 120s);
  ASSERT_EQ(got.size(), static_cast<size_t>(kCount));
  for (size_t i = 0; i < got.size(); ++i) {
    ASSERT_EQ(got[i].header().segment_index(), i);
    ASSERT_EQ(got[i].header().seq(), i + 1);
  }
  ExpectPeerSucceeded(*peer);
}

TEST_P(TransportTest, MalformedSamplesAreCountedPerReasonAndTheReaderKeepsGoing) {
  AllReaders readers(ReaderParticipant());
  auto& [segments, labelled, weights, status] = readers;
  auto peer = StartPeer("malformed");

  const auto got_segments = TakeN(segments, 1);
  ASSERT_EQ(got_segments.size(), 1u) << "the valid segment after the malformed ones never came";
  EXPECT_EQ(got_segments[0].header().format_version(), msg::kFormatVersion);
  const RejectionCounts r = segments.Rejections();
  EXPECT_EQ(r[RejectReason::kFormatVersion], 1u);
  EXPECT_EQ(r[RejectReason::kSizeMismatch], 1u);
  EXPECT_EQ(r[RejectReason::kNonFinite], 1u);
  EXPECT_EQ(r[RejectReason::kOutOfRange], 1u);
  EXPECT_EQ(r[RejectReason::kBadField], 1u);
  EXPECT_EQ(r.Total(), 5u);

  ASSERT_EQ(TakeN(labelled, 1).size(), 1u);
  EXPECT_EQ(labelled.Rejections()[RejectReason::kNonFinite], 1u);
  // Weights and status are keep-last per key: the valid sample and the malformed one have
  // different keys and may come in either order, so wait for both to be processed.
  std::vector<msg::PolicyWeights> got_weights = TakeN(weights, 1);
  ASSERT_EQ(got_weights.size(), 1u);
  EXPECT_EQ(got_weights[0].header().policy_version(), 3u);
  std::vector<msg::ProcessStatus> got_status = TakeN(status, 1);
  ASSERT_EQ(got_status.size(), 1u);
  ExpectPeerSucceeded(*peer);  // every reader acknowledged every sample, malformed ones included
  EXPECT_EQ(weights.Take(got_weights, 0ms), 0u);
  EXPECT_EQ(weights.Rejections()[RejectReason::kSizeMismatch], 1u);
  EXPECT_EQ(status.Take(got_status, 0ms), 0u);
  EXPECT_EQ(status.Rejections()[RejectReason::kBadField], 1u);
}

TEST_P(TransportTest, ReadersOfAnotherRunSeeNothing) {
  auto other_participant = ReaderParticipant(run_ + "-other");
  Reader<msg::TrajectorySegment> other(other_participant);
  Reader<msg::ProcessStatus> other_status(other_participant);
  AllReaders same(ReaderParticipant());
  auto peer = StartPeer("roundtrip");
  ASSERT_EQ(TakeN(same.segments, 1).size(), 1u);
  ASSERT_EQ(TakeN(same.status, 1).size(), 1u);
  ExpectPeerSucceeded(*peer);  // everything was delivered to the run's own readers
  std::vector<msg::TrajectorySegment> leaked;
  std::vector<msg::ProcessStatus> leaked_status;
  EXPECT_EQ(other.Take(leaked, 1s), 0u);
  EXPECT_EQ(other_status.Take(leaked_status, 0ms), 0u);
  EXPECT_EQ(other.MatchedWriters(), 0);
}

// A blocked Take and WaitForReaders return at once on shutdown (SIGINT/SIGTERM), on both vendors.
// Their timeouts exceed the test's ctest timeout, so only the wake-up can end them in time.
TEST_P(TransportTest, ShutdownWakesBlockedReadersAndWaiters) {
  auto participant = ReaderParticipant();
  Reader<msg::TrajectorySegment> reader(participant);
  Writer<msg::PolicyWeights> writer(participant, WeightsTopic());
  std::thread stopper([] { common::RequestShutdown(); });
  std::vector<msg::TrajectorySegment> got;
  EXPECT_EQ(reader.Take(got, std::chrono::hours(1)), 0u);
  EXPECT_FALSE(writer.WaitForReaders(1, std::chrono::hours(1)));
  stopper.join();
  common::ResetShutdownForTesting();
}

INSTANTIATE_TEST_SUITE_P(
    VendorPairs, TransportTest,
    ::testing::Values(VendorPair{"fastdds", "fastdds"}, VendorPair{"cyclone", "cyclone"},
                      VendorPair{"fastdds", "cyclone"}, VendorPair{"cyclone", "fastdds"},
                      // Shared memory between Fast DDS processes, and the
                      // UDP it keeps for Cyclone peers.
                      VendorPair{"fastdds+shm", "fastdds+shm"},
                      VendorPair{"fastdds+shm", "cyclone"}, VendorPair{"cyclone", "fastdds+shm"}),
    PairName);

// Participants that are clients of a Fast DDS discovery server (multicast off, no peers) find each
// other through it; the server runs on loopback like everything else.
TEST(DiscoveryServerTest, FastDdsClientsFindEachOtherThroughTheServer) {
  const char* server_binary = "/usr/bin/fast-discovery-server";
  if (access(server_binary, X_OK) != 0) {
    GTEST_SKIP() << server_binary << " is missing (Debian package fastdds-tools)";
  }
  common::ResetShutdownForTesting();
  const std::string port = std::to_string(12000 + getpid() % 1000);
  ChildProcess server({server_binary, "-i", "0", "-l", "127.0.0.1", "-p", port});
  const std::string run = testing::UniqueRunName("discovery-server");
  ChildProcess peer({FLAM_TRANSPORT_PEER, "--dds", "fastdds", "--run", run, "--scenario",
                     "roundtrip", "--discovery-server", "127.0.0.1:" + port});
  TransportConfig config = testing::TestConfig("fastdds", run);
  config.peers.clear();
  config.discovery_server = "127.0.0.1:" + port;
  AllReaders readers(Participant::Create(config));
  std::vector<msg::ProcessStatus> got;
  const auto deadline = std::chrono::steady_clock::now() + kDelivery;
  while (got.empty() && std::chrono::steady_clock::now() < deadline) readers.status.Take(got, 1s);
  ASSERT_EQ(got.size(), 1u) << "no status sample through the discovery server";
  EXPECT_EQ(got[0].process_id(), 7u);
  EXPECT_TRUE(peer.WaitForLine("done", kDelivery));
  EXPECT_EQ(peer.Terminate(kDelivery), 0);
}

// Unicast discovery probes max_participants_per_host ports per peer. With Fast DDS's default of 4,
// participants 5 and up on a host never find each other; here 8 do, all pairs.
TEST(UnicastDiscoveryTest, FastDdsFindsMoreThanFourParticipantsOnOneHost) {
  common::ResetShutdownForTesting();
  constexpr int kParticipants = 8;
  TransportConfig config = testing::TestConfig("fastdds", testing::UniqueRunName("many"));
  config.domain = testing::kTestDomain + 2;  // no other test uses it, so ids start at 0
  std::vector<std::shared_ptr<Participant>> participants;
  std::vector<std::unique_ptr<Writer<msg::ProcessStatus>>> writers;
  std::vector<std::unique_ptr<Reader<msg::ProcessStatus>>> readers;
  for (int i = 0; i < kParticipants; ++i) {
    participants.push_back(Participant::Create(config));
    writers.push_back(std::make_unique<Writer<msg::ProcessStatus>>(participants.back()));
    readers.push_back(std::make_unique<Reader<msg::ProcessStatus>>(participants.back()));
  }
  for (int i = 0; i < kParticipants; ++i) {
    EXPECT_TRUE(writers[i]->WaitForReaders(kParticipants, kDelivery))
        << "participant " << i << " matched " << writers[i]->MatchedReaders() << " readers";
  }
}

TEST(TransportConfigTest, DefaultsStayOnLoopbackWithUnicastDiscovery) {
  TransportConfig config;
  common::LoadConfigFromString(config, "");
  EXPECT_EQ(config.dds, "fastdds");
  EXPECT_EQ(config.interface, "lo");
  EXPECT_EQ(config.peers, std::vector<std::string>{"127.0.0.1"});
  EXPECT_FALSE(config.multicast);
  EXPECT_EQ(config.heartbeat_ms, 50);  // docs/transport.md §9: <= 100 ms
  EXPECT_EQ(config.socket_buffer_bytes, 4 << 20);
}

TEST(TransportConfigTest, YamlAndOverridesSetEveryField) {
  TransportConfig config;
  common::LoadConfigFromString(config,
                               "dds: cyclone\n"
                               "domain: 7\n"
                               "run: walk-a\n"
                               "interface: vethB\n"
                               "peers: [10.200.0.1, 10.200.0.2]\n"
                               "multicast: true\n"
                               "max_participants_per_host: 16\n"
                               "socket_buffer_bytes: 1048576\n",
                               {"heartbeat_ms=100", "discovery_server=10.200.0.1:11811"});
  EXPECT_EQ(config.dds, "cyclone");
  EXPECT_EQ(config.domain, 7);
  EXPECT_EQ(config.run, "walk-a");
  EXPECT_EQ(config.interface, "vethB");
  EXPECT_EQ(config.peers, (std::vector<std::string>{"10.200.0.1", "10.200.0.2"}));
  EXPECT_TRUE(config.multicast);
  EXPECT_EQ(config.max_participants_per_host, 16);
  EXPECT_EQ(config.socket_buffer_bytes, 1 << 20);
  EXPECT_EQ(config.heartbeat_ms, 100);
  EXPECT_EQ(config.discovery_server, "10.200.0.1:11811");
}

TEST(TransportConfigTest, BadValuesAreErrorsNamingTheKey) {
  const auto error_of = [](const std::string& yaml) {
    TransportConfig config;
    try {
      common::LoadConfigFromString(config, yaml);
    } catch (const common::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_of("dds: rti\n").find("'dds'"), std::string::npos);
  EXPECT_NE(error_of("domain: 233\n").find("'domain': value 233 is out of range"),
            std::string::npos);
  EXPECT_NE(error_of("heartbeat_ms: 0\n").find("'heartbeat_ms'"), std::string::npos);
  EXPECT_NE(error_of("heartbeat: 50\n").find("heartbeat"), std::string::npos);
  EXPECT_NE(error_of("peers: 127.0.0.1\n").find("'peers' must be a list"), std::string::npos);
}

TEST(TransportConfigTest, VendorNamesParseAndUnknownOnesAreErrors) {
  EXPECT_EQ(ParseVendor("fastdds"), Vendor::kFastDds);
  EXPECT_EQ(ParseVendor("cyclone"), Vendor::kCyclone);
  EXPECT_EQ(VendorName(Vendor::kCyclone), "cyclone");
  EXPECT_THROW(ParseVendor("opendds"), TransportError);
}

TEST(TransportConfigTest, ParticipantCreationRejectsAnInvalidConfig) {
  TransportConfig config = testing::TestConfig("cyclone", "bad run");
  EXPECT_THROW(Participant::Create(config), TransportError);
  config = testing::TestConfig("fastdds", "ok");
  config.interface = "nosuch0";
  EXPECT_THROW(Participant::Create(config), TransportError);
}

}  // namespace
}  // namespace flam::transport
