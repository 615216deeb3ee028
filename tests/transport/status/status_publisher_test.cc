// The status publisher against a reader of flam/status in the same participant, on loopback in a
// partition of the test's own. Periods are an hour unless the test is about the period, so that
// every status the test sees is one it asked for.
#include "transport/status/status_publisher.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <map>
#include <optional>
#include <set>

#include "common/shutdown.h"
#include "idl/status_names.h"
#include "tests/transport/test_samples.h"

namespace flam::status {
namespace {

using namespace std::chrono_literals;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

constexpr auto kDelivery = 30s;  // generous: ctest -j2 on a loaded 2-core machine

std::map<std::string, double> Metrics(const msg::ProcessStatus& s) {
  std::map<std::string, double> out;
  for (const auto& m : s.metrics()) out[m.name().to_string()] = m.value();
  return out;
}

class StatusPublisherTest : public ::testing::Test {
 protected:
  void SetUp() override {
    common::ResetShutdownForTesting();
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    participant_ = transport::Participant::Create(transport::testing::TestConfig(
        "fastdds", transport::testing::UniqueRunName(std::string("status-") + info->name())));
    reader_ = std::make_unique<transport::Reader<msg::ProcessStatus>>(participant_);
  }

  StatusOptions Options() {
    StatusOptions o;
    o.role = std::string(msg::status::kRoleActor);
    o.process_id = 7;
    o.task_id = "h1-stand-v0";
    o.run_seed = 5;
    o.period = std::chrono::hours(1);
    o.stop_ack_timeout = 2s;
    return o;
  }

  // Takes statuses until one satisfies `match`; nullopt when none did within kDelivery.
  std::optional<msg::ProcessStatus> WaitFor(
      const std::function<bool(const msg::ProcessStatus&)>& match) {
    const auto deadline = std::chrono::steady_clock::now() + kDelivery;
    std::vector<msg::ProcessStatus> batch;
    while (std::chrono::steady_clock::now() < deadline) {
      batch.clear();
      reader_->Take(batch, 200ms);
      for (const auto& s : batch) {
        if (match(s)) return s;
      }
    }
    return std::nullopt;
  }

  std::shared_ptr<transport::Participant> participant_;
  std::unique_ptr<transport::Reader<msg::ProcessStatus>> reader_;
  common::MetricsRegistry registry_;
};

TEST_F(StatusPublisherTest, AnnouncesItselfAsStartingAtOnce) {
  StatusPublisher publisher(participant_, registry_, Options());
  const auto s = WaitFor([](const msg::ProcessStatus&) { return true; });
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->role().to_string(), "actor");
  EXPECT_EQ(s->process_id(), 7u);
  EXPECT_EQ(s->state().to_string(), "starting");
  EXPECT_EQ(s->pid(), static_cast<uint32_t>(getpid()));
  EXPECT_FALSE(s->host().to_string().empty());
  EXPECT_EQ(s->header().task_id().to_string(), "h1-stand-v0");
  EXPECT_EQ(s->header().seed(), 5u);
  EXPECT_EQ(s->header().format_version(), msg::kFormatVersion);
}

TEST_F(StatusPublisherTest, PublishesAStateChangeWithoutWaitingForThePeriod) {
  StatusPublisher publisher(participant_, registry_, Options());
  publisher.SetWeightsVersion(3);
  publisher.SetState(msg::status::kStateRunning);
  const auto s =
      WaitFor([](const msg::ProcessStatus& s) { return s.state().to_string() == "running"; });
  ASSERT_TRUE(s.has_value()) << "no 'running' status within the delivery bound";
  EXPECT_EQ(s->weights_version(), 3u);
  EXPECT_EQ(publisher.state(), "running");
}

TEST_F(StatusPublisherTest, CarriesTheRegistryUnderStatusNamesAndPrometheusNames) {
  StatusCounter(registry_, msg::status::kEnvSteps, "env steps").Add(41);
  transport::RejectionCounts rejected;
  rejected.by_reason[static_cast<size_t>(transport::RejectReason::kWrongShape)] = 2;
  SetRejections(registry_, rejected);
  StatusPublisher publisher(participant_, registry_, Options());
  publisher.PublishNow();
  const auto s = WaitFor([](const msg::ProcessStatus& s) { return Metrics(s).count("env_steps"); });
  ASSERT_TRUE(s.has_value());
  const auto metrics = Metrics(*s);
  EXPECT_EQ(metrics.at("env_steps"), 41);
  EXPECT_EQ(metrics.at("rejected.wrong_shape"), 2);
  EXPECT_EQ(metrics.count("rejected.size_mismatch"), 0u) << "only non-zero reasons are listed";
  EXPECT_TRUE(metrics.count("uptime_s"));
  const std::string prometheus = registry_.RenderPrometheus();
  EXPECT_THAT(prometheus, HasSubstr("flam_env_steps 41\n"));
  EXPECT_THAT(prometheus, HasSubstr("flam_rejected{reason=\"wrong_shape\"} 2\n"));
}

TEST_F(StatusPublisherTest, RatesAreCountsPerSecondOfTheInjectedClock) {
  std::atomic<double> now_s{100.0};
  StatusOptions o = Options();
  o.clock = [&now_s] { return now_s.load(); };
  o.rates = {{std::string(msg::status::kEnvSteps), std::string(msg::status::kEnvStepsPerS)}};
  common::Counter& steps = StatusCounter(registry_, msg::status::kEnvSteps, "env steps");
  StatusPublisher publisher(participant_, registry_, std::move(o));
  publisher.PublishNow();  // the rate meter's first sample: 0 steps at t = 100 s
  steps.Add(100);
  now_s = 102.0;
  publisher.PublishNow();
  const auto s = WaitFor([](const msg::ProcessStatus& s) {
    return Metrics(s).count("env_steps_per_s") && Metrics(s).at("env_steps") == 100;
  });
  ASSERT_TRUE(s.has_value());
  EXPECT_DOUBLE_EQ(Metrics(*s).at("env_steps_per_s"), 50.0);  // 100 steps in 2 s
  EXPECT_DOUBLE_EQ(Metrics(*s).at("uptime_s"), 2.0);
  EXPECT_THAT(registry_.RenderPrometheus(), HasSubstr("flam_env_steps_per_s 50\n"));
}

TEST_F(StatusPublisherTest, KeepsOnlyTheNewestReturnsOldestFirst) {
  StatusOptions o = Options();
  o.max_recent_returns = 3;
  StatusPublisher publisher(participant_, registry_, std::move(o));
  for (float r : {1.0f, 2.0f, 3.0f, 4.0f, 5.0f}) publisher.AddReturn(r);
  publisher.PublishNow();
  const auto s = WaitFor([](const msg::ProcessStatus& s) { return !s.recent_returns().empty(); });
  ASSERT_TRUE(s.has_value());
  EXPECT_THAT(s->recent_returns(), ElementsAre(3.0f, 4.0f, 5.0f));
}

TEST_F(StatusPublisherTest, StopPublishesAFinalStoppingStatusAndThenNothing) {
  StatusPublisher publisher(participant_, registry_, Options());
  publisher.Stop();
  const auto s =
      WaitFor([](const msg::ProcessStatus& s) { return s.state().to_string() == "stopping"; });
  ASSERT_TRUE(s.has_value());
  const uint64_t published = publisher.published();
  publisher.SetState(msg::status::kStateRunning);
  publisher.PublishNow();  // returns at once: the publisher has stopped
  EXPECT_EQ(publisher.published(), published);
  EXPECT_EQ(publisher.state(), "stopping");
}

TEST_F(StatusPublisherTest, PublishesEveryPeriodWithoutBeingAsked) {
  StatusOptions o = Options();
  o.period = 50ms;
  StatusPublisher publisher(participant_, registry_, std::move(o));
  // Each status carries uptime_s; three different values means three periodic publications.
  std::set<double> uptimes;
  const auto s = WaitFor([&](const msg::ProcessStatus& s) {
    uptimes.insert(Metrics(s).at("uptime_s"));
    return uptimes.size() >= 3;
  });
  EXPECT_TRUE(s.has_value()) << "fewer than 3 periodic statuses within the delivery bound";
}

TEST(StatusNamesTest, StatusNamesDropThePrometheusPrefixAndKeepOthers) {
  EXPECT_EQ(PrometheusName("env_steps"), "flam_env_steps");
  EXPECT_EQ(StatusMetricName("flam_rejected.wrong_shape"), "rejected.wrong_shape");
  EXPECT_EQ(StatusMetricName("other_metric"), "other_metric");
}

}  // namespace
}  // namespace flam::status
