#include "transport/fastdds/send_timeout_shortcut.h"

#include <sys/socket.h>
#include <sys/time.h>

#include <atomic>
#include <cerrno>
#include <cstring>

#include "common/log.h"
#include "transport/fastdds/interposer.h"

namespace {

using SetsockoptFn = int (*)(int, int, int, const void*, socklen_t);

std::atomic<SetsockoptFn> real_setsockopt{nullptr};
std::atomic<bool> shortcut_enabled{false};

// The C library's setsockopt(), found once.
SetsockoptFn RealSetsockopt() {
  return flam::transport::fastdds::CachedNextDefinition(real_setsockopt, "setsockopt");
}

// The kernel's own test for a socket timeout it refuses with EDOM.
bool RefusedTimeout(int level, int name, const void* value, socklen_t length) {
  if (level != SOL_SOCKET || (name != SO_SNDTIMEO && name != SO_RCVTIMEO)) return false;
  if (value == nullptr || length != sizeof(timeval)) return false;
  timeval tv{};
  std::memcpy(&tv, value, sizeof(tv));
  return tv.tv_usec < 0 || tv.tv_usec >= 1'000'000;
}

}  // namespace

// The process's setsockopt(): the Fast DDS library binds to this definition rather than the C
// library's (an executable's symbols come first).
// NOLINTNEXTLINE(readability-identifier-naming): the C library's name, on purpose
extern "C" __attribute__((visibility("default"))) int setsockopt(int fd, int level, int name,
                                                                 const void* value,
                                                                 socklen_t length) noexcept {
  if (shortcut_enabled.load(std::memory_order_relaxed) &&
      RefusedTimeout(level, name, value, length)) {
    errno = EDOM;
    return -1;
  }
  return RealSetsockopt()(fd, level, name, value, length);
}

namespace flam::transport::fastdds {

void SetSendTimeoutShortcut(bool enabled) {
  if (enabled && !SendTimeoutShortcutInterposed()) {
    spdlog::warn(
        "transport.send_timeout_shortcut: this executable's setsockopt() is the C library's, so "
        "Fast DDS's refused send timeouts still enter the kernel (docs/transport.md §1)");
  }
  shortcut_enabled.store(enabled, std::memory_order_relaxed);
}

bool SendTimeoutShortcutInterposed() {
  return BindsTo("setsockopt", reinterpret_cast<const void*>(&setsockopt));
}

}  // namespace flam::transport::fastdds
