// Two "hosts" as network namespaces joined by a veth pair (docs/transport.md §11): the learner and
// the reward service in namespace A (10.200.0.1), two actors in namespace B (10.200.0.2). Each host
// runs the multi-host procedure of the README: the same run file and the same host list
// everywhere, and `deploy/flam up --hosts FILE --host NAME` on each host, which starts the roles of
// its line. The run file names the NIC (both ends of the pair have the same name, as hosts with the
// same NIC would) and picks the discovery: multicast, or a Fast DDS discovery server that host A
// starts. Skipped when network namespaces cannot be made (not root).
#include <gtest/gtest.h>

#include <fstream>
#include <memory>

#include "tests/system/system_run.h"

namespace flam::system_test {
namespace {

using namespace std::chrono_literals;

constexpr auto kWait = 150s;
constexpr auto kSeenFromB = 60s;
constexpr int kSeedSteps = 300;  // TinyRunYaml's learner.seed_steps

std::unique_ptr<NetnsPair> MakeNetnsOrSkip(const std::string& tag, std::string& why) {
  try {
    return std::make_unique<NetnsPair>(tag);
  } catch (const std::exception& e) {
    why = e.what();
    return nullptr;
  }
}

// Starts host A and host B of one run and waits until the actors in B act with weights the
// learner in A trained, seen from both sides.
void RunOnTwoHosts(const NetnsPair& ns, const std::string& tag, int domain,
                   const std::string& transport_yaml, const std::string& host_a_line) {
  const std::string yaml = TinyRunYaml(transport_yaml);
  SystemRun a(tag, domain, yaml, ns.a(), "hostA");
  SystemRun b(tag, domain, yaml, ns.b(), "hostB");
  ASSERT_EQ(a.name(), b.name());
  const auto hosts = a.config().parent_path() / "hosts";
  std::ofstream(hosts) << "# <host> <roles> [key=value ...] (deploy/hosts.example)\n"
                       << host_a_line << "\n"
                       << "hostB actors actors=2 actor_id_base=0\n";
  const CommandResult up_a = a.Flam("up", {"--hosts", hosts.string(), "--host", "hostA"});
  ASSERT_EQ(up_a.exit_code, 0) << up_a.output;
  const CommandResult up_b = b.Flam("up", {"--hosts", hosts.string(), "--host", "hostB"});
  ASSERT_EQ(up_b.exit_code, 0) << up_b.output;
  EXPECT_EQ(a.Pid("actor-0"), -1) << "host A must not start actors";
  EXPECT_EQ(b.Pid("learner"), -1) << "host B must not start a learner";

  std::string last;
  const auto trained = a.WaitFor(
      4,
      [](const Snapshot& s) {
        return s.alive() == 4 && s.Metric("learner", 0, "updates") > kSeedSteps &&
               s.Metric("reward", 0, "segments_in") > 0 && s.WeightsVersion("actor", 0) >= 2 &&
               s.WeightsVersion("actor", 1) >= 2;
      },
      kWait, &last);
  ASSERT_TRUE(trained.has_value()) << "seen from host A:\n" << last;
  // A monitor started in B discovers A's participants anew; on a loaded machine a busy learner's
  // status can take longer than one flam-top window to arrive, so B is polled like A was.
  const auto from_b = b.WaitFor(
      4,
      [](const Snapshot& s) {
        return s.alive() == 4 && s.Metric("learner", 0, "updates") > kSeedSteps;
      },
      kSeenFromB, &last);
  EXPECT_TRUE(from_b.has_value()) << "seen from host B:\n" << last;
}

TEST(TwoHostsTest, RunWorksAcrossAVethPairWithMulticastDiscovery) {
  std::string why;
  const auto ns = MakeNetnsOrSkip("mc", why);
  if (!ns) GTEST_SKIP() << "cannot make network namespaces (needs root): " << why;
  RunOnTwoHosts(*ns, "two-hosts-mc", 124,
                "transport:\n"
                "  interface: " +
                    ns->interface() +
                    "\n"
                    "  multicast: true\n"
                    "  peers: []\n",
                "hostA learner,reward");
}

TEST(TwoHostsTest, RunWorksAcrossAVethPairWithADiscoveryServer) {
  std::string why;
  const auto ns = MakeNetnsOrSkip("ds", why);
  if (!ns) GTEST_SKIP() << "cannot make network namespaces (needs root): " << why;
  const std::string server = std::string(NetnsPair::kAddressA) + ":11811";
  RunOnTwoHosts(*ns, "two-hosts-ds", 125,
                "transport:\n"
                "  interface: " +
                    ns->interface() +
                    "\n"
                    "  multicast: false\n"
                    "  peers: []\n"
                    "  discovery_server: " +
                    server + "\n",
                "hostA learner,reward,discovery discovery=" + server);
}

}  // namespace
}  // namespace flam::system_test
