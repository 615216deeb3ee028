// What the transport's own definitions of C library functions share (thread_id_cache.cc defines
// `syscall`, send_timeout_shortcut.cc `setsockopt`; docs/transport.md §1): finding the C library's
// definition to pass calls on to, and checking that the process binds to ours.
#pragma once

namespace flam::transport::fastdds {

// The definition of `name` after this executable's, the C library's (dlsym RTLD_NEXT). Aborts
// with a message naming it when there is none. Uses no function-local static (the C++ runtime's
// guard for one waits through syscall(SYS_futex)).
void* NextDefinition(const char* name) noexcept;

// Whether the process's `name`, the definition a library's undefined reference binds to, is
// `ours`.
bool BindsTo(const char* name, const void* ours) noexcept;

}  // namespace flam::transport::fastdds
