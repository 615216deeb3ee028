#include "common/shutdown.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <condition_variable>
#include <csignal>
#include <map>
#include <mutex>
#include <thread>

namespace flam::common {
namespace {

std::atomic<bool> g_requested{false};
int g_pipe[2] = {-1, -1};

struct State {
  // Held while callbacks run, so that RemoveShutdownCallback returns only once its callback can no
  // longer be running. Recursive: a callback may remove itself.
  std::recursive_mutex running;
  std::mutex mu;
  std::condition_variable cv;
  std::map<int, std::function<void()>> callbacks;  // guarded by mu
  int next_id = 0;
};

State& GetState() {
  static State* state = new State();  // never destroyed: signal paths may run during exit
  return *state;
}

void Notify() {
  State& s = GetState();
  int end;  // callbacks added from now on run at once in AddShutdownCallback
  {
    std::lock_guard lock(s.mu);
    if (g_requested.exchange(true)) return;  // another thread is notifying (or did)
    end = s.next_id;
  }
  s.cv.notify_all();
  std::lock_guard running(s.running);
  for (int id = 0; id < end; ++id) {
    std::function<void()> cb;
    {
      std::lock_guard lock(s.mu);
      auto it = s.callbacks.lower_bound(id);
      if (it == s.callbacks.end() || it->first >= end) break;
      id = it->first;
      cb = it->second;
    }
    cb();  // outside mu: a callback may add or remove callbacks
  }
}

// The write end is non-blocking: a full pipe already holds a request, and a handler that blocked
// would hang whichever thread the signal interrupted (a storm of SIGTERMs once hung a checkpoint).
extern "C" void OnSignal(int) {
  const int saved = errno;
  const char byte = 1;
  [[maybe_unused]] ssize_t n = write(g_pipe[1], &byte, 1);
  errno = saved;
}

}  // namespace

void InstallShutdownHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (pipe2(g_pipe, O_CLOEXEC) != 0) return;
    fcntl(g_pipe[1], F_SETFL, fcntl(g_pipe[1], F_GETFL) | O_NONBLOCK);
    std::thread([] {  // drains the pipe for the life of the process; Notify is idempotent
      char bytes[256];
      while (true) {
        if (read(g_pipe[0], bytes, sizeof bytes) > 0) Notify();
      }
    })
        .detach();
    struct sigaction sa = {};
    sa.sa_handler = OnSignal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
  });
}

void RequestShutdown() { Notify(); }

bool ShutdownRequested() { return g_requested.load(); }

bool WaitForShutdown(std::chrono::nanoseconds timeout) {
  State& s = GetState();
  std::unique_lock lock(s.mu);
  return s.cv.wait_for(lock, timeout, [] { return g_requested.load(); });
}

int AddShutdownCallback(const std::function<void()>& wake) {
  State& s = GetState();
  int id;
  bool already;
  {
    std::lock_guard lock(s.mu);
    id = s.next_id++;
    s.callbacks[id] = wake;
    already = g_requested.load();
  }
  if (already) wake();
  return id;
}

void RemoveShutdownCallback(int id) {
  State& s = GetState();
  {
    std::lock_guard lock(s.mu);
    s.callbacks.erase(id);
  }
  std::lock_guard wait_for_running_callbacks(s.running);
}

void ResetShutdownForTesting() {
  State& s = GetState();
  std::lock_guard lock(s.mu);
  g_requested.store(false);
}

}  // namespace flam::common
