#include "transport/fastdds/interposer.h"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>

namespace flam::transport::fastdds {

void* NextDefinition(const char* name) noexcept {
  void* fn = dlsym(RTLD_NEXT, name);
  if (fn == nullptr) {
    constexpr char kPrefix[] = "flam transport: the C library's ";
    constexpr char kSuffix[] = "() was not found\n";
    [[maybe_unused]] ssize_t written = write(STDERR_FILENO, kPrefix, sizeof(kPrefix) - 1);
    written = write(STDERR_FILENO, name, std::strlen(name));
    written = write(STDERR_FILENO, kSuffix, sizeof(kSuffix) - 1);
    std::abort();
  }
  return fn;
}

bool BindsTo(const char* name, const void* ours) noexcept {
  return dlsym(RTLD_DEFAULT, name) == ours;
}

}  // namespace flam::transport::fastdds
