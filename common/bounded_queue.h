// A bounded FIFO between threads: Push waits while the queue is full (back-pressure reaches the
// producer), Pop waits for an item or Close; a producer that must not block waits for room with a
// deadline instead (WaitForRoom) and then pushes. Thread-safe. The actor's segment queue and the
// reward service's per-worker batch queues are this class.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>

namespace flam::common {

template <class T>
class BoundedQueue {
 public:
  using Clock = std::chrono::steady_clock;

  explicit BoundedQueue(size_t capacity) : capacity_(capacity == 0 ? 1 : capacity) {}

  // Waits until there is room, then appends. Returns false (the item is not consumed) only once
  // the queue is closed.
  bool Push(T& item) {
    std::unique_lock lock(mu_);
    if (items_.size() >= capacity_) ++full_waits_;
    not_full_.wait(lock, [&] { return items_.size() < capacity_ || closed_; });
    if (closed_) return false;
    items_.push_back(std::move(item));
    not_empty_.notify_one();
    return true;
  }
  bool Push(T&& item) { return Push(item); }

  // Waits for an item; nullopt once the queue is closed and drained.
  std::optional<T> Pop() {
    std::unique_lock lock(mu_);
    not_empty_.wait(lock, [&] { return !items_.empty() || closed_; });
    if (items_.empty()) return std::nullopt;
    T item = std::move(items_.front());
    items_.pop_front();
    not_full_.notify_one();
    return item;
  }

  // Waits until there is room, the deadline passes, the queue is closed, or `stop()` holds after a
  // Wake; true when there is room.
  template <class Stop>
  bool WaitForRoom(Clock::time_point deadline, Stop stop) {
    std::unique_lock lock(mu_);
    not_full_.wait_until(lock, deadline,
                         [&] { return items_.size() < capacity_ || closed_ || stop(); });
    return items_.size() < capacity_ && !closed_;
  }

  // Wakes every waiter to re-check its condition (for a shutdown callback).
  void Wake() {
    std::lock_guard lock(mu_);
    not_full_.notify_all();
    not_empty_.notify_all();
  }

  // No more pushes; Pop still returns what is queued.
  void Close() {
    std::lock_guard lock(mu_);
    closed_ = true;
    not_full_.notify_all();
    not_empty_.notify_all();
  }

  size_t size() const {
    std::lock_guard lock(mu_);
    return items_.size();
  }

  // The sum of `measure(item)` over the queued items (e.g. segments in queued batches).
  template <class Measure>
  size_t Sum(Measure measure) const {
    std::lock_guard lock(mu_);
    size_t n = 0;
    for (const T& item : items_) n += measure(item);
    return n;
  }

  // Pushes that found the queue full and had to wait.
  uint64_t full_waits() const {
    std::lock_guard lock(mu_);
    return full_waits_;
  }

 private:
  const size_t capacity_;
  mutable std::mutex mu_;  // guards everything below
  std::condition_variable not_full_;
  std::condition_variable not_empty_;
  std::deque<T> items_;
  bool closed_ = false;
  uint64_t full_waits_ = 0;
};

}  // namespace flam::common
