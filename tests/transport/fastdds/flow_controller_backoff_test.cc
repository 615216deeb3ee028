// The process's pthread_create() and pthread_mutex_trylock()
// (transport/fastdds/flow_controller_backoff.h): a Fast DDS participant's flow-controller thread is
// recognised when it starts and runs SCHED_BATCH; such a thread sleeps after a try_lock that finds
// its lock taken, and no other thread does; every other thread starts as before, its argument
// unread; and the Fast DDS and C++ libraries bind to these definitions.
#include "transport/fastdds/flow_controller_backoff.h"

#include <dlfcn.h>
#include <gtest/gtest.h>
#include <pthread.h>
#include <sched.h>
#include <sys/types.h>

#include <cerrno>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>

#include "tests/transport/test_samples.h"
#include "transport/transport.h"

namespace flam::transport::fastdds {
namespace {

class FlowControllerBackoffTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!kFlowControllerBackoffBuilt) {
      GTEST_SKIP() << "a sanitizer build leaves pthread_create and pthread_mutex_trylock to the "
                      "sanitizer's runtime";
    }
    SetFlowControllerBackoff(true);
  }
  void TearDown() override { SetFlowControllerBackoff(true); }  // the transport's default
};

// Threads of this process whose scheduling policy is SCHED_BATCH.
int BatchThreads() {
  int batch = 0;
  for (const auto& task : std::filesystem::directory_iterator("/proc/self/task")) {
    const pid_t tid = std::stoi(task.path().filename().string());
    if (sched_getscheduler(tid) == SCHED_BATCH) ++batch;
  }
  return batch;
}

// What try_lock on a taken mutex does in a thread of its own, marked as a flow controller or not:
// its result and the sleeps the thread took.
struct TryResult {
  int result = -1;
  std::uint64_t backoffs = 0;
};
TryResult TryInThread(pthread_mutex_t* mutex, bool flow_controller) {
  TryResult r;
  std::thread([&] {
    if (flow_controller) detail::MarkCurrentThreadAsFlowController();
    const std::uint64_t before = detail::CurrentThreadBackoffs();
    r.result = pthread_mutex_trylock(mutex);
    if (r.result == 0) pthread_mutex_unlock(mutex);
    r.backoffs = detail::CurrentThreadBackoffs() - before;
  }).join();
  return r;
}

TEST_F(FlowControllerBackoffTest, TheFastDdsAndCppLibrariesBindToTheseDefinitions) {
  EXPECT_TRUE(FlowControllerBackoffInterposed());
  void* fastdds = dlopen("libfastrtps.so.2.9", RTLD_NOW | RTLD_NOLOAD);
  ASSERT_NE(fastdds, nullptr) << "this test links Fast DDS";
  for (const char* name : {"pthread_create", "pthread_mutex_trylock"}) {
    Dl_info info{};
    ASSERT_NE(dladdr(dlsym(RTLD_DEFAULT, name), &info), 0) << name;
    EXPECT_EQ(std::string(info.dli_fname).find("libc.so"), std::string::npos)
        << name << ": " << info.dli_fname;
  }
  dlclose(fastdds);
}

// Polls `condition` for up to 30 s: a new thread runs (and sets its policy) when the scheduler
// lets it, and one that was joined leaves /proc/self/task a moment after the join returns.
template <typename Condition>
bool Eventually(Condition condition) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (!condition()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

TEST_F(FlowControllerBackoffTest, AParticipantsFlowControllerThreadIsRecognisedAndRunsBatch) {
  const std::uint64_t recognised = FlowControllerThreadsRecognised();
  const int batch = BatchThreads();
  {
    auto participant =
        Participant::Create(testing::TestConfig("fastdds", testing::UniqueRunName("fc")));
    EXPECT_GT(FlowControllerThreadsRecognised(), recognised)
        << "a participant's reliable built-in writers start its flow-controller thread";
    EXPECT_TRUE(Eventually([&] { return BatchThreads() > batch; }));
  }
  EXPECT_TRUE(Eventually([&] { return BatchThreads() == batch; }))
      << "the recognised thread ends with its participant";
}

TEST_F(FlowControllerBackoffTest, WithTheBackoffOffNoThreadIsRecognised) {
  // Off both ways: in a process of its own the first participant sets the option from its config.
  SetFlowControllerBackoff(false);
  TransportConfig config = testing::TestConfig("fastdds", testing::UniqueRunName("fc-off"));
  config.flow_controller_backoff = false;
  const std::uint64_t recognised = FlowControllerThreadsRecognised();
  auto participant = Participant::Create(config);
  EXPECT_EQ(FlowControllerThreadsRecognised(), recognised);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // time for a thread to start
  EXPECT_EQ(BatchThreads(), 0);
}

TEST_F(FlowControllerBackoffTest, OnlyAFlowControllerThreadSleepsAfterATakenLock) {
  pthread_mutex_t mutex = PTHREAD_MUTEX_INITIALIZER;
  ASSERT_EQ(pthread_mutex_lock(&mutex), 0);
  const TryResult plain = TryInThread(&mutex, false);
  EXPECT_EQ(plain.result, EBUSY);
  EXPECT_EQ(plain.backoffs, 0U);
  const TryResult marked = TryInThread(&mutex, true);
  EXPECT_EQ(marked.result, EBUSY) << "the backoff does not change the answer";
  EXPECT_EQ(marked.backoffs, 1U);
  SetFlowControllerBackoff(false);
  EXPECT_EQ(TryInThread(&mutex, true).backoffs, 0U) << "off: a taken lock is answered at once";
  SetFlowControllerBackoff(true);
  ASSERT_EQ(pthread_mutex_unlock(&mutex), 0);
  const TryResult free = TryInThread(&mutex, true);
  EXPECT_EQ(free.result, 0);
  EXPECT_EQ(free.backoffs, 0U) << "a lock that is free is taken without a pause";
}

TEST_F(FlowControllerBackoffTest, MarkingMakesTheThreadSchedBatch) {
  int policy = -1;
  std::thread([&] {
    detail::MarkCurrentThreadAsFlowController();
    sched_param param{};
    pthread_getschedparam(pthread_self(), &policy, &param);
  }).join();
  EXPECT_EQ(policy, SCHED_BATCH);
}

// A C thread's argument need not point anywhere: it must be passed on unread.
void* ReturnArgument(void* arg) { return arg; }

TEST_F(FlowControllerBackoffTest, OtherThreadsStartAsBeforeTheirArgumentUnread) {
  const std::uint64_t recognised = FlowControllerThreadsRecognised();
  pthread_t thread{};
  void* const not_a_pointer = reinterpret_cast<void*>(std::uintptr_t{1});
  ASSERT_EQ(pthread_create(&thread, nullptr, &ReturnArgument, not_a_pointer), 0);
  void* returned = nullptr;
  ASSERT_EQ(pthread_join(thread, &returned), 0);
  EXPECT_EQ(returned, not_a_pointer);
  ASSERT_EQ(pthread_create(&thread, nullptr, &ReturnArgument, nullptr), 0);
  ASSERT_EQ(pthread_join(thread, nullptr), 0);
  int policy = -1;
  std::thread([&] {
    sched_param param{};
    pthread_getschedparam(pthread_self(), &policy, &param);
  }).join();
  EXPECT_EQ(policy, SCHED_OTHER) << "a std::thread that runs no flow controller is left alone";
  EXPECT_EQ(FlowControllerThreadsRecognised(), recognised);
}

}  // namespace
}  // namespace flam::transport::fastdds
