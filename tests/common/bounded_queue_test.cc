#include "common/bounded_queue.h"

#include <gtest/gtest.h>

#include <atomic>
#include <future>
#include <thread>
#include <vector>

namespace flam::common {
namespace {

using namespace std::chrono_literals;

TEST(BoundedQueueTest, KeepsOrderAndDrainsAfterClose) {
  BoundedQueue<int> q(4);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(q.Push(i));
  q.Close();
  int x = 9;
  EXPECT_FALSE(q.Push(x));  // refused, not consumed
  EXPECT_EQ(x, 9);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(q.Pop(), i);
  EXPECT_EQ(q.Pop(), std::nullopt);
}

TEST(BoundedQueueTest, PushWaitsWhileFullAndCountsTheWait) {
  BoundedQueue<int> q(1);
  EXPECT_TRUE(q.Push(1));
  std::promise<void> pushed;
  std::thread producer([&] {
    q.Push(2);
    pushed.set_value();
  });
  auto done = pushed.get_future();
  EXPECT_EQ(done.wait_for(50ms), std::future_status::timeout);  // full: the producer waits
  EXPECT_EQ(q.Pop(), 1);
  done.wait();
  producer.join();
  EXPECT_EQ(q.full_waits(), 1u);
  EXPECT_EQ(q.Pop(), 2);
}

TEST(BoundedQueueTest, WaitForRoomEndsAtTheDeadlineOrWhenStoppedAndWoken) {
  BoundedQueue<std::vector<int>> q(1);
  EXPECT_TRUE(q.WaitForRoom(BoundedQueue<int>::Clock::now(), [] { return false; }));
  q.Push(std::vector<int>{1, 2, 3});
  EXPECT_EQ(q.Sum([](const auto& v) { return v.size(); }), 3u);
  EXPECT_FALSE(q.WaitForRoom(BoundedQueue<int>::Clock::now() + 20ms, [] { return false; }));
  std::atomic<bool> stop = false;
  auto waiter = std::async(std::launch::async, [&] {
    return q.WaitForRoom(BoundedQueue<int>::Clock::now() + 1h, [&] { return stop.load(); });
  });
  stop = true;
  q.Wake();
  EXPECT_FALSE(waiter.get());  // woken by the stop, still no room
}

}  // namespace
}  // namespace flam::common
