// A foreign process for the system tests' bad-input checks: joins a run and publishes samples that
// the run's processes must reject, count and survive, then waits for their acknowledgment and
// exits.
//   foreign_publisher --run R --domain D --dds V --kind KIND [--readers N] [--task ID]
// KIND:
//   garbage-segments      three TrajectorySegments that fail the transport's validation: sequence
//                         lengths that do not match the size fields (size_mismatch), a NaN
//                         observation (non_finite), another IDL version (format_version)
//   unknown-task-segment  a well-formed segment of a task no reward constant exists for
//                         (unknown_task at the reward service)
//   wrong-shape-weights   well-formed PolicyWeights of the run's task for a 7-obs / 3-action model
//                         under the run's learner id (wrong_shape at every actor), with a version
//                         above any real one
// and well-formed, finite samples that a hostile member could write:
//   hostile-segments      to the reward service: an observation of 1e30 (out_of_range) and a
//                         segment of l_s + 1 = 146 steps (size_mismatch)
//   hostile-labelled      straight to the learner: an observation of 1e30 (out_of_range) and
//                         R = 100 per step, which is not Eq. 7 of the sample's own fields
//                         (inconsistent)
//   foreign-weights       weights that fit the run's H1 task, from a learner id nobody started
//                         (foreign_writer at every actor)
//   far-future-weights    the same under the run's learner id with version 4294967295
//                         (out_of_range at every actor that already applied weights)
// and well-formed samples from actor ids the run did not admit (run.actor_ids):
//   unadmitted-segments   8 segments of actors 5000-5007 (foreign_writer at the reward service)
//   unadmitted-labelled   8 labelled segments of actors 5000-5007, R = Eq. 7, straight to the
//                         learner (foreign_writer)
//   flood-labelled        one-segment labelled episodes (l_s = 50 steps, R = Eq. 7) of actor 208,
//                         an id the run admits, straight to the learner, as fast as it takes them,
//                         for --seconds: the learner must keep it to its fair share of the steps
//                         (learner.fair_share_factor) and go on training on the real actors
//   status-spam           2,000 statuses of invented actors 300-2299 from host "intruder" and a
//                         "stopping" learner 9 from "intruder-2", kept published for --seconds
//                         (flam-top must still show the run's own processes first and mark these)
// Prints "published N" on success; exits 1 when no reader matched within 30 s.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <thread>

#include "tests/learner/service/process_test_support.h"
#include "tests/transport/test_samples.h"
#include "transport/transport.h"

namespace {

using namespace std::chrono_literals;
namespace msg = flam::msg;
namespace transport = flam::transport;

// Actor ids of a hostile member: admitted by the run (run.actor_ids' default 0-255), never started
// by the tests (0, 1, ...).
constexpr uint32_t kForeignActor = 200;
// Ids no run admits.
constexpr uint32_t kUnadmittedActor = 5000;
constexpr int kUnadmittedWriters = 8;
// A weights version no test run reaches, so that an actor would take these weights if it did not
// check their shape.
constexpr uint32_t kForeignVersion = 1'000'000;
constexpr uint32_t kForeignLearner = 77;

std::vector<msg::TrajectorySegment> GarbageSegments() {
  using transport::testing::MakeSegment;
  msg::TrajectorySegment short_obs = MakeSegment(kForeignActor, 0, 10, 51, 19);
  short_obs.obs().resize(short_obs.obs().size() - 1);  // one float short of (n_steps + 1) x obs_dim
  msg::TrajectorySegment nan_obs = MakeSegment(kForeignActor + 1, 0, 10, 51, 19);
  nan_obs.obs()[3] = std::numeric_limits<float>::quiet_NaN();
  msg::TrajectorySegment other_version = MakeSegment(kForeignActor + 2, 0, 10, 51, 19);
  other_version.header().format_version(msg::kFormatVersion + 98);
  return {short_obs, nan_obs, other_version};
}

msg::TrajectorySegment UnknownTaskSegment() {
  msg::TrajectorySegment s = transport::testing::MakeSegment(kForeignActor + 3, 0, 10, 51, 19);
  s.header().task_id("h1-juggle-v0");
  s.eval(false);
  return s;
}

// The run's learner id (run.learner_id's default): what a hostile member would claim.
constexpr uint32_t kRunLearner = 0;

std::vector<msg::TrajectorySegment> HostileSegments(const std::string& task) {
  using transport::testing::MakeSegment;
  msg::TrajectorySegment huge = MakeSegment(kForeignActor + 4, 0, 10, 51, 19);
  huge.header().task_id(task);
  huge.obs()[7] = 1e30f;
  msg::TrajectorySegment too_long = MakeSegment(kForeignActor + 5, 0, 146, 51, 19);
  too_long.header().task_id(task);
  return {huge, too_long};
}

std::vector<msg::LabelledSegment> HostileLabelled(const std::string& task) {
  using transport::testing::MakeLabelled;
  msg::LabelledSegment huge = MakeLabelled(kForeignActor + 6, 0, 10, 51, 19);
  huge.header().task_id(task);
  huge.obs()[2] = 1e30f;
  msg::LabelledSegment forged = MakeLabelled(kForeignActor + 7, 0, 10, 51, 19);
  forged.header().task_id(task);
  for (float& r : forged.reward()) r = 100.0f;
  return {huge, forged};
}

// Well-formed samples of `task` (MakeSegment or MakeLabelled) from kUnadmittedWriters actor ids the
// run does not admit.
template <class T, class Make>
std::vector<T> Unadmitted(const std::string& task, Make make) {
  std::vector<T> out;
  for (int i = 0; i < kUnadmittedWriters; ++i) {
    out.push_back(make(kUnadmittedActor + i, 0, 10, 51, 19));
    out.back().header().task_id(task);
  }
  return out;
}

constexpr uint32_t kFloodActor = kForeignActor + 8;
constexpr uint32_t kFloodSteps = 50;  // TinyRunYaml's run.segment_steps

// Writes one-segment episodes of kFloodActor for `seconds`, waits out back-pressure, then for the
// acknowledgments. Prints "published N".
int Flood(std::shared_ptr<transport::Participant> participant, const std::string& task, int readers,
          double seconds) {
  transport::Writer<msg::LabelledSegment> writer(std::move(participant));
  if (!writer.WaitForReaders(readers, 30s)) {
    std::cerr << "foreign_publisher: fewer than " << readers << " reader(s) matched in 30 s\n";
    return 1;
  }
  msg::LabelledSegment s = transport::testing::MakeLabelled(kFloodActor, 0, kFloodSteps, 51, 19);
  s.header().task_id(task);
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  uint64_t written = 0;
  // Episode ids of its own: actor 208 is nobody else's.
  for (uint64_t episode = 1'000'000; std::chrono::steady_clock::now() < end; ++episode) {
    s.header().episode_id(episode);
    if (writer.Write(s)) ++written;
  }
  // The reader's backlog at the end (its resource limits' worth) is taken at the learner's ingest
  // rate, which a loaded 2-core host can slow to a few hundred segments per second.
  if (!writer.WaitForAcknowledgments(60s)) {
    std::cerr << "foreign_publisher: not acknowledged within 60 s\n";
    return 1;
  }
  std::cout << "published " << written << std::endl;
  return 0;
}

std::vector<msg::ProcessStatus> StatusSpam() {
  std::vector<msg::ProcessStatus> out;
  for (uint32_t id = 300; id < 2300; ++id) {
    out.push_back(transport::testing::MakeStatus(id));
    out.back().host("intruder");
  }
  msg::ProcessStatus learner = transport::testing::MakeStatus(9);
  learner.role("learner");
  learner.state("stopping");
  learner.host("intruder-2");  // its own host: kept whatever order the 2,000 others arrive in
  out.push_back(learner);
  return out;
}

msg::PolicyWeights Weights(const std::string& task, int obs_dim, int action_dim, uint32_t learner,
                           uint32_t version) {
  const flam::learner::ExportedPolicy exported = flam::testing::TinyExport(obs_dim, action_dim);
  msg::PolicyWeights w;
  w.learner_id(learner);
  w.header().format_version(msg::kFormatVersion);
  w.header().policy_version(version);
  w.header().task_id(task);
  w.act_randomly(false);
  w.model_spec(exported.model_spec);
  w.tensor_numel(exported.tensor_numel);
  w.data(exported.data);
  return w;
}

msg::PolicyWeights WrongShapeWeights(const std::string& task) {
  return Weights(task, 7, 3, kRunLearner, kForeignVersion);
}

template <class T>
int Publish(std::shared_ptr<transport::Participant> participant, const std::vector<T>& samples,
            int readers, double linger_s = 0) {
  transport::TopicSpec spec = transport::DefaultTopic<T>();
  spec.max_instances = static_cast<int>(samples.size()) + 1;
  transport::Writer<T> writer(std::move(participant), spec);
  if (!writer.WaitForReaders(readers, 30s)) {
    std::cerr << "foreign_publisher: fewer than " << readers << " reader(s) matched in 30 s\n";
    return 1;
  }
  for (const T& s : samples) {
    while (!writer.WriteAsIs(s)) {
    }
  }
  if (!writer.WaitForAcknowledgments(10s)) {
    std::cerr << "foreign_publisher: not acknowledged within 10 s\n";
    return 1;
  }
  std::cout << "published " << samples.size() << std::endl;
  std::this_thread::sleep_for(std::chrono::duration<double>(linger_s));  // keeps them published
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"publishes samples a FLAM run must reject"};
  transport::TransportConfig config;
  std::string kind, task = "h1-stand-v0";
  int readers = 1;
  app.add_option("--run", config.run)->required();
  app.add_option("--domain", config.domain)->required();
  app.add_option("--dds", config.dds);
  app.add_option("--kind", kind)
      ->required()
      ->check(CLI::IsMember({"garbage-segments", "unknown-task-segment", "wrong-shape-weights",
                             "hostile-segments", "hostile-labelled", "foreign-weights",
                             "far-future-weights", "unadmitted-segments", "unadmitted-labelled",
                             "flood-labelled", "status-spam"}));
  app.add_option("--readers", readers, "readers to wait for before publishing");
  app.add_option("--task", task, "weights and labelled segments: the run's (H1) task");
  double seconds = 0;
  app.add_option("--seconds", seconds,
                 "status-spam: seconds to keep the statuses published; flood-labelled: seconds to "
                 "flood");
  CLI11_PARSE(app, argc, argv);
  try {
    auto participant = transport::Participant::Create(config);
    if (kind == "garbage-segments") return Publish(participant, GarbageSegments(), readers);
    if (kind == "unknown-task-segment") {
      return Publish(participant, std::vector{UnknownTaskSegment()}, readers);
    }
    if (kind == "hostile-segments") return Publish(participant, HostileSegments(task), readers);
    if (kind == "hostile-labelled") return Publish(participant, HostileLabelled(task), readers);
    if (kind == "unadmitted-segments") {
      return Publish(participant,
                     Unadmitted<msg::TrajectorySegment>(task, transport::testing::MakeSegment),
                     readers);
    }
    if (kind == "unadmitted-labelled") {
      return Publish(participant,
                     Unadmitted<msg::LabelledSegment>(task, transport::testing::MakeLabelled),
                     readers);
    }
    if (kind == "status-spam") return Publish(participant, StatusSpam(), readers, seconds);
    if (kind == "flood-labelled") return Flood(participant, task, readers, seconds);
    // H1: 51 observations, 19 actions (tasks/catalogue.cc).
    if (kind == "foreign-weights") {
      return Publish(participant, std::vector{Weights(task, 51, 19, kForeignLearner, 2)}, readers);
    }
    if (kind == "far-future-weights") {
      return Publish(participant, std::vector{Weights(task, 51, 19, kRunLearner, 4'294'967'295u)},
                     readers);
    }
    return Publish(participant, std::vector{WrongShapeWeights(task)}, readers);
  } catch (const std::exception& e) {
    std::cerr << "foreign_publisher: " << e.what() << "\n";
    return 1;
  }
}
