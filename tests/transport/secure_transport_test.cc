// DDS-Security on both vendors and across them (docs/security.md), on loopback: a peer process
// (tests/transport/transport_peer.cc, scenario "publish") writes with one process's identity, this
// process reads with another's. The run's CAs, certificates and signed documents are made by the
// launcher's own script (deploy/security/pki.sh) with openssl, as deploy/flam makes them.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "common/child_process.h"
#include "common/shutdown.h"
#include "tests/transport/test_samples.h"
#include "transport/transport.h"

namespace flam::transport {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using common::ChildProcess;

constexpr auto kPeerStart = 60s;
constexpr auto kDelivery = 60s;
// How long a reader waits for a sample that must not arrive (the peer waits as long for a match).
constexpr int kRefusedS = 8;

struct VendorPair {
  const char* writer;
  const char* reader;
};

void PrintTo(const VendorPair& pair, std::ostream* os) {
  *os << pair.writer << " -> " << pair.reader;
}

std::string PairName(const ::testing::TestParamInfo<VendorPair>& info) {
  const auto name = [](std::string_view v) { return v == "fastdds" ? "FastDds" : "Cyclone"; };
  return std::string(name(info.param.writer)) + "To" + name(info.param.reader);
}

// Runs `script` with bash; true if it exited 0.
bool Bash(const std::string& script) {
  const fs::path file = fs::temp_directory_path() / fmt::format("flam-pki-{}.sh", getpid());
  std::ofstream(file) << script;
  const int status = std::system(fmt::format("bash '{}'", file.string()).c_str());
  fs::remove(file);
  return status != -1 && WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

std::vector<std::string> ReadLines(const fs::path& file) {
  std::vector<std::string> lines;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) lines.push_back(line);
  }
  return lines;
}

class SecureTransportTest : public ::testing::TestWithParam<VendorPair> {
 protected:
  void SetUp() override {
    common::ResetShutdownForTesting();
    run_ = testing::UniqueRunName("secure");
    dir_ = fs::temp_directory_path() / fmt::format("flam-secure-test-{}", getpid());
    fs::remove_all(dir_);
    // The run's PKI (every role; the writing side's processes on the peer's vendor, the reading
    // side's on this process's, as deploy/flam issues them), a second run's PKI ("other", whose
    // actor the run must not trust), and per process the --set flags deploy/flam would pass.
    const std::string script = fmt::format(
        R"(set -e
source '{pki}'
FLAM_SECURITY_TOOL='{tool}'
issue() {{
  local dir=$1 run=$2; shift 2
  PKI_DOC_FLAGS=(--run "$run" --domain {domain})
  pki_init "$dir" "$run" 30
  while (($#)); do pki_issue "$dir" "$1" "$2" "$3" 30; pki_flags "$dir" "$1" >"$dir/$1.flags"; shift 3; done
}}
issue '{dir}/run' '{run}' actor-0 actor {writer} reward-1 reward {writer} learner-w learner {writer} \
  actor-1 actor {reader} reward-0 reward {reader} learner learner {reader} monitor monitor {reader}
issue '{dir}/other' '{run}' actor-0 actor {writer}
)",
        fmt::arg("pki", FLAM_PKI_SCRIPT), fmt::arg("tool", FLAM_SECURITY_TOOL),
        fmt::arg("domain", testing::kTestDomain), fmt::arg("dir", dir_.string()),
        fmt::arg("run", run_), fmt::arg("writer", GetParam().writer),
        fmt::arg("reader", GetParam().reader));
    ASSERT_TRUE(Bash(script)) << "deploy/security/pki.sh could not make the test PKI";
  }
  void TearDown() override { fs::remove_all(dir_); }

  // The --set flags of process `name` of the run (or of the other run's PKI).
  std::vector<std::string> Flags(std::string_view name, std::string_view pki = "run") const {
    return ReadLines(dir_ / pki / fmt::format("{}.flags", name));
  }

  std::unique_ptr<ChildProcess> StartPeer(std::string_view topic, std::vector<std::string> sets,
                                          int match_timeout_s = 60) {
    std::vector<std::string> argv = {FLAM_TRANSPORT_PEER,
                                     "--dds",
                                     GetParam().writer,
                                     "--run",
                                     run_,
                                     "--scenario",
                                     "publish",
                                     "--topic",
                                     std::string(topic),
                                     "--match-timeout-s",
                                     std::to_string(match_timeout_s)};
    for (size_t i = 0; i + 1 < sets.size(); i += 2) {  // pairs "--set" "key=value"
      argv.push_back("--set");
      argv.push_back(sets[i + 1]);
    }
    return std::make_unique<ChildProcess>(argv);
  }

  std::shared_ptr<Participant> ReaderParticipant(std::string_view name) const {
    TransportConfig config = testing::TestConfig(GetParam().reader, run_);
    std::vector<std::string> sets;
    const auto flags = Flags(name);
    for (size_t i = 0; i + 1 < flags.size(); i += 2) sets.push_back(flags[i + 1]);
    testing::ApplyTransportOverrides(config, sets);
    return Participant::Create(config);
  }

  // Takes samples of T for `timeout`, or until the first one.
  template <class T>
  size_t TakeOne(Reader<T>& reader, std::chrono::milliseconds timeout) {
    std::vector<T> got;
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (got.empty() && std::chrono::steady_clock::now() < deadline) {
      reader.Take(got, 500ms);
    }
    return got.size();
  }

  // The writer `writer_name` publishes one sample on `topic`; the reader `reader_name` must get it.
  template <class T>
  void ExpectDelivered(std::string_view topic, std::string_view writer_name,
                       std::string_view reader_name) {
    auto participant = ReaderParticipant(reader_name);
    Reader<T> reader(participant);
    auto peer = StartPeer(topic, Flags(writer_name));
    EXPECT_EQ(TakeOne(reader, kDelivery), 1u)
        << writer_name << " -> " << reader_name << " on " << topic << ": nothing arrived";
    EXPECT_TRUE(peer->WaitForLine("done", kPeerStart));
    EXPECT_EQ(peer->Terminate(30s), 0);
  }

  // The peer writing `topic` with `sets` must not reach the run's `reader_name` (never matched).
  template <class T>
  void ExpectNotDelivered(std::string_view topic, std::vector<std::string> sets,
                          std::string_view reader_name) {
    auto participant = ReaderParticipant(reader_name);
    Reader<T> reader(participant);
    auto peer = StartPeer(topic, std::move(sets), kRefusedS);
    EXPECT_EQ(TakeOne(reader, std::chrono::seconds(kRefusedS)), 0u);
    EXPECT_EQ(reader.MatchedWriters(), 0);
    auto line = peer->ReadLine(kPeerStart);
    ASSERT_TRUE(line.has_value());
    EXPECT_EQ(*line, "unmatched");
    EXPECT_EQ(peer->Terminate(30s), 0);
  }

  // The peer must refuse to start: its line "error ..." must contain `expected`.
  void ExpectPeerRefused(std::string_view topic, std::vector<std::string> sets,
                         std::string_view expected) {
    auto peer = StartPeer(topic, std::move(sets));
    auto line = peer->WaitForLine("error", kPeerStart);
    ASSERT_TRUE(line.has_value()) << "the peer started although it should have been refused";
    EXPECT_NE(line->find(expected), std::string::npos) << *line;
    EXPECT_EQ(peer->Wait(30s), 2);
  }

  std::string run_;
  fs::path dir_;
};

// Flags of actor-0 with one of its files replaced by `file`.
std::vector<std::string> WithFile(std::vector<std::string> sets, std::string_view key,
                                  const fs::path& file) {
  const std::string prefix = fmt::format("transport.security.{}=", key);
  for (auto& set : sets) {
    if (set.starts_with(prefix)) set = prefix + file.string();
  }
  return sets;
}

// What a process's own vendor refuses when it starts: the reader's vendor plays no part, so these
// run once per vendor.
class SecureRefusalTest : public SecureTransportTest {};

// Every topic between the roles that own it, with the certificates and permissions of each.
TEST_P(SecureTransportTest, SegmentsGoFromAnActorToARewardService) {
  ExpectDelivered<msg::TrajectorySegment>("segments", "actor-0", "reward-0");
}

TEST_P(SecureTransportTest, LabelledSegmentsGoFromARewardServiceToTheLearner) {
  ExpectDelivered<msg::LabelledSegment>("labelled", "reward-1", "learner");
}

TEST_P(SecureTransportTest, WeightsGoFromTheLearnerToAnActor) {
  ExpectDelivered<msg::PolicyWeights>("weights", "learner-w", "actor-1");
}

TEST_P(SecureTransportTest, StatusGoesFromAnActorToTheMonitor) {
  ExpectDelivered<msg::ProcessStatus>("status", "actor-0", "monitor");
}

TEST_P(SecureTransportTest, AParticipantWithoutSecurityIsNeverMatched) {
  ExpectNotDelivered<msg::TrajectorySegment>("segments", {}, "reward-0");
}

TEST_P(SecureTransportTest, ACertificateOfAnotherRunsCaIsNeverMatched) {
  ExpectNotDelivered<msg::TrajectorySegment>("segments", Flags("actor-0", "other"), "reward-0");
}

// Per role: what the permissions do not grant cannot be created, whatever the process tries.
TEST_P(SecureRefusalTest, AnActorCannotPublishWeightsOrLabelledSegments) {
  ExpectPeerRefused("weights", Flags("actor-0"), "do not grant it");
  ExpectPeerRefused("labelled", Flags("actor-0"), "do not grant it");
}

TEST_P(SecureRefusalTest, TheMonitorCannotPublishStatus) {
  ExpectPeerRefused("status", Flags("monitor"), "do not grant it");
}

// One role's certificate with another role's permissions: the permissions name another subject.
TEST_P(SecureRefusalTest, ACertificateCannotBeUsedWithAnotherRolesPermissions) {
  auto sets = Flags("actor-0");
  const auto learner = Flags("learner");
  for (size_t i = 1; i < sets.size(); i += 2) {
    if (sets[i].starts_with("transport.security.permissions=")) {
      sets[i] = learner[i];  // same order of flags for every process (pki_flags)
    }
  }
  ExpectPeerRefused("weights", sets, "with DDS-Security");
}

// An identity certificate is not a permissions CA: permissions it signed itself are refused.
TEST_P(SecureRefusalTest, PermissionsSignedByTheProcessItselfAreRefused) {
  const fs::path forged = dir_ / "forged.p7s";
  ASSERT_TRUE(Bash(fmt::format(
      "set -e; '{tool}' permissions --certificate '{dir}/run/actor-0/cert.pem' --role learner "
      "--run '{run}' --domain {domain} "
      ">'{dir}/forged.xml'; openssl smime -sign -text -in '{dir}/forged.xml' -out '{forged}' "
      "-signer '{dir}/run/actor-0/cert.pem' -inkey '{dir}/run/actor-0/key.pem'",
      fmt::arg("tool", FLAM_SECURITY_TOOL), fmt::arg("run", run_),
      fmt::arg("domain", testing::kTestDomain), fmt::arg("dir", dir_.string()),
      fmt::arg("forged", forged.string()))));
  ExpectPeerRefused("weights", WithFile(Flags("actor-0"), "permissions", forged),
                    "with DDS-Security");
}

// A certificate of the run's CA, for the right key and subject, but expired.
TEST_P(SecureRefusalTest, AnExpiredCertificateIsRefused) {
  const fs::path expired = dir_ / "expired.pem";
  ASSERT_TRUE(Bash(fmt::format(
      "set -e; cd '{dir}/run'; subject=$(openssl x509 -in actor-0/cert.pem -noout -subject "
      "-nameopt compat | sed 's/^subject=//'); openssl req -new -key actor-0/key.pem -subj "
      "\"$subject\" -out '{dir}/expired.csr'; openssl x509 -req -in '{dir}/expired.csr' -CA "
      "identity_ca.pem -CAkey identity_ca.key -set_serial 7 -days -1 -sha256 -out '{out}'",
      fmt::arg("dir", dir_.string()), fmt::arg("out", expired.string()))));
  ExpectPeerRefused("segments", WithFile(Flags("actor-0"), "certificate", expired),
                    "with DDS-Security");
}

// The actor's signed permissions with one topic changed after signing.
TEST_P(SecureRefusalTest, TamperedPermissionsAreRefused) {
  const fs::path tampered = dir_ / "tampered.p7s";
  ASSERT_TRUE(Bash(fmt::format(
      "set -e; sed 's|<topic>flam/segments</topic>|<topic>flam/weights</topic>|' "
      "'{dir}/run/actor-0/permissions.p7s' >'{out}'; ! cmp -s '{dir}/run/actor-0/permissions.p7s' "
      "'{out}'",
      fmt::arg("dir", dir_.string()), fmt::arg("out", tampered.string()))));
  ExpectPeerRefused("weights", WithFile(Flags("actor-0"), "permissions", tampered),
                    "with DDS-Security");
}

INSTANTIATE_TEST_SUITE_P(VendorPairs, SecureTransportTest,
                         ::testing::Values(VendorPair{"fastdds", "fastdds"},
                                           VendorPair{"cyclone", "cyclone"},
                                           VendorPair{"fastdds", "cyclone"},
                                           VendorPair{"cyclone", "fastdds"}),
                         PairName);

INSTANTIATE_TEST_SUITE_P(Vendors, SecureRefusalTest,
                         ::testing::Values(VendorPair{"fastdds", "fastdds"},
                                           VendorPair{"cyclone", "cyclone"}),
                         PairName);

}  // namespace
}  // namespace flam::transport
