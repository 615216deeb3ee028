// What the transport's own definitions of C library functions share (thread_id_cache.cc defines
// `syscall`, send_timeout_shortcut.cc `setsockopt`; docs/transport.md §1): finding the C library's
// definition to pass calls on to, and checking that the process binds to ours.
#pragma once

#include <atomic>

namespace flam::transport::fastdds {

// The definition of `name` after this executable's, the C library's (dlsym RTLD_NEXT). Aborts
// with a message naming it when there is none. Uses no function-local static (the C++ runtime's
// guard for one waits through syscall(SYS_futex)).
void* NextDefinition(const char* name) noexcept;

// NextDefinition(name) as a `Fn`, found once and kept in `cache` (an atomic of the caller's, not a
// function-local static, for the reason above).
template <typename Fn>
Fn CachedNextDefinition(std::atomic<Fn>& cache, const char* name) noexcept {
  Fn fn = cache.load(std::memory_order_acquire);
  if (fn != nullptr) return fn;
  fn = reinterpret_cast<Fn>(NextDefinition(name));
  cache.store(fn, std::memory_order_release);
  return fn;
}

// Whether the process's `name`, the definition a library's undefined reference binds to, is
// `ours`.
bool BindsTo(const char* name, const void* ours) noexcept;

}  // namespace flam::transport::fastdds
