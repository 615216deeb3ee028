#include "transport/fastdds/thread_id_cache.h"

#include <pthread.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <cstdarg>
#include <mutex>

#include "common/log.h"
#include "transport/fastdds/interposer.h"

namespace {

using SyscallFn = long (*)(long, ...);

std::atomic<SyscallFn> real_syscall{nullptr};
std::atomic<bool> cache_enabled{false};
// This thread's id as the kernel gave it; 0 until asked. A thread keeps its id for its whole life;
// only fork() gives the calling thread a new one (in the child), which ForgetThreadId handles.
constinit thread_local long cached_tid = 0;

// The C library's syscall(), found once. Nothing here may use a function-local static: the C++
// runtime's guard for those waits through syscall(SYS_futex) and would come back here.
SyscallFn RealSyscall() {
  return flam::transport::fastdds::CachedNextDefinition(real_syscall, "syscall");
}

void ForgetThreadId() { cached_tid = 0; }

}  // namespace

// The process's syscall(): the Fast DDS library binds to this definition rather than the C
// library's (an executable's symbols come first). Every call but SYS_gettid with the cache on goes
// on unchanged, with the six argument registers the kernel interface has, as the C library's own
// syscall() reads them.
// NOLINTNEXTLINE(readability-identifier-naming): the C library's name, on purpose
extern "C" __attribute__((visibility("default"))) long syscall(long number, ...) noexcept {
  if (number == SYS_gettid && cache_enabled.load(std::memory_order_relaxed)) {
    if (cached_tid == 0) cached_tid = RealSyscall()(SYS_gettid);
    return cached_tid;
  }
  va_list args;
  va_start(args, number);
  const long a = va_arg(args, long);
  const long b = va_arg(args, long);
  const long c = va_arg(args, long);
  const long d = va_arg(args, long);
  const long e = va_arg(args, long);
  const long f = va_arg(args, long);
  va_end(args);
  return RealSyscall()(number, a, b, c, d, e, f);
}

namespace flam::transport::fastdds {

void SetThreadIdCache(bool enabled) {
  if (enabled) {
    static std::once_flag once;
    std::call_once(once, [] {
      RealSyscall();
      pthread_atfork(nullptr, nullptr, ForgetThreadId);
      if (!ThreadIdCacheInterposed()) {
        spdlog::warn(
            "transport.thread_id_cache: this executable's syscall() is the C library's, so Fast "
            "DDS asks the kernel for thread ids on every datagram (docs/transport.md §1)");
      }
    });
  }
  cache_enabled.store(enabled, std::memory_order_relaxed);
}

bool ThreadIdCacheInterposed() {
  return BindsTo("syscall", reinterpret_cast<const void*>(&syscall));
}

}  // namespace flam::transport::fastdds
