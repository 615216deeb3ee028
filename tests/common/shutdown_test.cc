#include "common/shutdown.h"

#include <gtest/gtest.h>

#include <atomic>
#include <csignal>
#include <future>
#include <thread>

namespace flam::common {
namespace {

TEST(ShutdownTest, SigtermWakesWaitersAndCallbacks) {
  ResetShutdownForTesting();
  InstallShutdownHandlers();
  std::atomic<int> woken{0};
  std::promise<void> called;
  std::future<void> done = called.get_future();
  const int id = AddShutdownCallback([&] {
    if (woken++ == 0) called.set_value();
  });
  std::thread waiter([&] { EXPECT_TRUE(WaitForShutdown(std::chrono::seconds(30))); });
  EXPECT_FALSE(ShutdownRequested());
  std::raise(SIGTERM);
  waiter.join();
  EXPECT_TRUE(ShutdownRequested());
  // The callbacks run on the notifying thread after it has woken the waiters, so the waiter can
  // return before they have run.
  EXPECT_EQ(done.wait_for(std::chrono::seconds(30)), std::future_status::ready);
  EXPECT_EQ(woken.load(), 1);
  RemoveShutdownCallback(id);
  ResetShutdownForTesting();
}

// A supervisor that repeats SIGTERM must not hang its child: more signals than the self-pipe holds
// (64 KiB on Linux), then a second round after a reset still wakes the process.
TEST(ShutdownTest, ASignalStormNeitherBlocksTheHandlerNorLosesALaterRequest) {
  ResetShutdownForTesting();
  InstallShutdownHandlers();
  for (int i = 0; i < 200000; ++i) std::raise(SIGTERM);  // hung in write() before the fix
  EXPECT_TRUE(WaitForShutdown(std::chrono::seconds(30)));
  ResetShutdownForTesting();
  std::raise(SIGTERM);
  EXPECT_TRUE(WaitForShutdown(std::chrono::seconds(30)));
  ResetShutdownForTesting();
}

TEST(ShutdownTest, WaitTimesOutWithoutRequest) {
  ResetShutdownForTesting();
  EXPECT_FALSE(WaitForShutdown(std::chrono::milliseconds(1)));
}

TEST(ShutdownTest, CallbacksRunOnceAndNotAfterRemoval) {
  ResetShutdownForTesting();
  std::atomic<int> kept{0}, removed{0}, late{0};
  const int a = AddShutdownCallback([&] { kept++; });
  const int b = AddShutdownCallback([&] { removed++; });
  RemoveShutdownCallback(b);
  RequestShutdown();
  RequestShutdown();  // idempotent
  EXPECT_EQ(kept.load(), 1);
  EXPECT_EQ(removed.load(), 0);
  const int c = AddShutdownCallback([&] { late++; });  // already requested: runs at once
  EXPECT_EQ(late.load(), 1);
  RemoveShutdownCallback(a);
  RemoveShutdownCallback(c);
  ResetShutdownForTesting();
}

}  // namespace
}  // namespace flam::common
