#include "transport/fastdds/flow_controller_backoff.h"

#include <dlfcn.h>
#include <pthread.h>
#include <sched.h>
#include <time.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <new>

#include "common/log.h"
#include "transport/fastdds/interposer.h"

namespace {

using StartRoutine = void* (*)(void*);
using PthreadCreateFn = int (*)(pthread_t*, const pthread_attr_t*, StartRoutine, void*);
using TrylockFn = int (*)(pthread_mutex_t*);

std::atomic<bool> backoff_enabled{false};
std::atomic<std::uint64_t> threads_recognised{0};
std::atomic<std::uint64_t> backoffs{0};

// Set first thing by a recognised flow-controller thread; a plain thread-local flag (no
// constructor, so reading it takes no lock).
thread_local bool is_flow_controller = false;
thread_local std::uint64_t thread_backoffs = 0;

#if FLAM_FLOW_CONTROLLER_BACKOFF_BUILT

std::atomic<PthreadCreateFn> real_pthread_create{nullptr};
std::atomic<TrylockFn> real_trylock{nullptr};

// Whether a thread about to start runs a Fast DDS flow controller. Only a thread that std::thread
// starts (its start routine lies in the C++ library) is looked at: its argument is then the C++
// library's thread state, an object whose first word points into the vtable of its type, and
// that type names the function the thread runs (Fast DDS exports the vtable's symbol). Any other
// thread's argument is not read.
bool RunsFlowController(StartRoutine start, void* arg) {
  if (start == nullptr || arg == nullptr) return false;
  Dl_info routine{};
  if (dladdr(reinterpret_cast<void*>(start), &routine) == 0 || routine.dli_fname == nullptr ||
      std::strstr(routine.dli_fname, "libstdc++") == nullptr) {
    return false;
  }
  void* vtable = nullptr;
  std::memcpy(&vtable, arg, sizeof(vtable));
  Dl_info type{};
  if (dladdr(vtable, &type) == 0 || type.dli_sname == nullptr) return false;
  return std::strstr(type.dli_sname, "_State_impl") != nullptr &&
         std::strstr(type.dli_sname, "8eprosima") != nullptr &&
         std::strstr(type.dli_sname, "18FlowControllerImpl") != nullptr;
}

struct Start {
  StartRoutine routine;
  void* arg;
};

void* StartFlowController(void* start) {
  const Start s = *static_cast<Start*>(start);
  delete static_cast<Start*>(start);
  flam::transport::fastdds::detail::MarkCurrentThreadAsFlowController();
  return s.routine(s.arg);
}

#endif  // FLAM_FLOW_CONTROLLER_BACKOFF_BUILT

}  // namespace

#if FLAM_FLOW_CONTROLLER_BACKOFF_BUILT

// The process's pthread_create() and pthread_mutex_trylock(): the C++ and Fast DDS libraries bind
// to these definitions rather than the C library's (an executable's symbols come first).
// NOLINTNEXTLINE(readability-identifier-naming): the C library's name, on purpose
extern "C" __attribute__((visibility("default"))) int pthread_create(pthread_t* thread,
                                                                     const pthread_attr_t* attr,
                                                                     StartRoutine routine,
                                                                     void* arg) noexcept {
  PthreadCreateFn create =
      flam::transport::fastdds::CachedNextDefinition(real_pthread_create, "pthread_create");
  if (!backoff_enabled.load(std::memory_order_relaxed) || !RunsFlowController(routine, arg)) {
    return create(thread, attr, routine, arg);
  }
  auto* start = new (std::nothrow) Start{routine, arg};
  if (start == nullptr) return create(thread, attr, routine, arg);  // started as it was asked
  const int result = create(thread, attr, &StartFlowController, start);
  if (result != 0) {
    delete start;
  } else {
    threads_recognised.fetch_add(1, std::memory_order_relaxed);
  }
  return result;
}

// NOLINTNEXTLINE(readability-identifier-naming): the C library's name, on purpose
extern "C" __attribute__((visibility("default"))) int pthread_mutex_trylock(
    pthread_mutex_t* mutex) noexcept {
  const int result =
      flam::transport::fastdds::CachedNextDefinition(real_trylock, "pthread_mutex_trylock")(mutex);
  if (result == EBUSY && is_flow_controller && backoff_enabled.load(std::memory_order_relaxed)) {
    backoffs.fetch_add(1, std::memory_order_relaxed);
    ++thread_backoffs;
    timespec pause{0, flam::transport::fastdds::kFlowControllerRetryMicroseconds * 1000L};
    nanosleep(&pause, nullptr);
  }
  return result;
}

#endif  // FLAM_FLOW_CONTROLLER_BACKOFF_BUILT

namespace flam::transport::fastdds {

void SetFlowControllerBackoff(bool enabled) {
  if (enabled && kFlowControllerBackoffBuilt && !FlowControllerBackoffInterposed()) {
    spdlog::warn(
        "transport.flow_controller_backoff: this executable's pthread_create() or "
        "pthread_mutex_trylock() is the C library's, so Fast DDS's flow-controller threads still "
        "retry a taken lock at once (docs/transport.md §1)");
  }
  backoff_enabled.store(enabled, std::memory_order_relaxed);
}

bool FlowControllerBackoffInterposed() {
#if !FLAM_FLOW_CONTROLLER_BACKOFF_BUILT
  return false;
#else
  return BindsTo("pthread_create", reinterpret_cast<const void*>(&pthread_create)) &&
         BindsTo("pthread_mutex_trylock", reinterpret_cast<const void*>(&pthread_mutex_trylock));
#endif
}

std::uint64_t FlowControllerThreadsRecognised() {
  return threads_recognised.load(std::memory_order_relaxed);
}

std::uint64_t FlowControllerBackoffs() { return backoffs.load(std::memory_order_relaxed); }

namespace detail {

void MarkCurrentThreadAsFlowController() {
  is_flow_controller = true;
  // SCHED_BATCH keeps the thread's share of the CPU but does not let its wake-ups preempt a
  // running thread: the writer that holds the lock. Refused (it never is for an unprivileged
  // thread lowering its own policy), the backoff alone still applies.
  sched_param param{};
  param.sched_priority = 0;
  pthread_setschedparam(pthread_self(), SCHED_BATCH, &param);
}

std::uint64_t CurrentThreadBackoffs() { return thread_backoffs; }

}  // namespace detail

}  // namespace flam::transport::fastdds
