// The process's syscall() (transport/fastdds/thread_id_cache.h): thread ids from the cache are the
// kernel's, in every thread and in a forked child; every other call reaches the kernel unchanged,
// errors and six-argument calls included; and the Fast DDS library binds to it.
#include "transport/fastdds/thread_id_cache.h"

#include <dlfcn.h>
#include <gtest/gtest.h>
#include <sys/mman.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <thread>
#include <vector>

namespace flam::transport::fastdds {
namespace {

// The kernel's answer without going through syscall(): glibc's gettid() makes the call itself.
long KernelThreadId() { return gettid(); }

class ThreadIdCacheTest : public ::testing::Test {
 protected:
  void SetUp() override { SetThreadIdCache(true); }
  void TearDown() override { SetThreadIdCache(true); }  // the transport's default
};

TEST_F(ThreadIdCacheTest, TheFastDdsLibraryBindsToThisSyscall) {
  EXPECT_TRUE(ThreadIdCacheInterposed());
  void* fastdds = dlopen("libfastrtps.so.2.9", RTLD_NOW | RTLD_NOLOAD);
  ASSERT_NE(fastdds, nullptr) << "this test links Fast DDS";
  // What a library's undefined `syscall` resolves to: the first definition in the global scope.
  Dl_info info{};
  ASSERT_NE(dladdr(dlsym(RTLD_DEFAULT, "syscall"), &info), 0);
  EXPECT_EQ(std::string(info.dli_fname).find("libc.so"), std::string::npos) << info.dli_fname;
  dlclose(fastdds);
}

TEST_F(ThreadIdCacheTest, EveryThreadGetsItsOwnKernelId) {
  constexpr int kThreads = 8;
  std::vector<long> cached(kThreads), kernel(kThreads);
  std::vector<std::thread> threads;
  threads.reserve(kThreads);
  for (int i = 0; i < kThreads; ++i) {
    threads.emplace_back([&, i] {
      for (int k = 0; k < 100; ++k) cached[i] = syscall(SYS_gettid);
      kernel[i] = KernelThreadId();
    });
  }
  for (auto& t : threads) t.join();
  for (int i = 0; i < kThreads; ++i) {
    EXPECT_EQ(cached[i], kernel[i]) << "thread " << i;
    for (int j = 0; j < i; ++j) EXPECT_NE(cached[i], cached[j]);
  }
  EXPECT_EQ(syscall(SYS_gettid), KernelThreadId());
}

// fork() gives the calling thread a new id in the child; a stale cache would hand the child its
// parent's, and Fast DDS's lock-owner checks would then fail in the child.
TEST_F(ThreadIdCacheTest, AForkedChildGetsItsNewId) {
  for (const bool from_main_thread : {true, false}) {
    int status = -1;
    auto fork_and_check = [&] {
      ASSERT_GT(syscall(SYS_gettid), 0);  // the cache holds this thread's id
      const pid_t child = fork();
      ASSERT_NE(child, -1);
      if (child == 0) {
        // The forking thread is the child's only thread: its id is the child's pid.
        _exit(syscall(SYS_gettid) == getpid() && syscall(SYS_gettid) == KernelThreadId() ? 0 : 1);
      }
      ASSERT_EQ(waitpid(child, &status, 0), child);
    };
    if (from_main_thread) {
      fork_and_check();
    } else {
      std::thread(fork_and_check).join();
    }
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0) << (from_main_thread ? "main thread" : "other thread");
  }
}

TEST_F(ThreadIdCacheTest, OtherCallsReachTheKernelWithTheirArgumentsAndErrors) {
  EXPECT_EQ(syscall(SYS_getpid), getpid());
  errno = 0;
  EXPECT_EQ(syscall(SYS_close, -1), -1);
  EXPECT_EQ(errno, EBADF);
  // Six arguments.
  constexpr size_t kBytes = 1 << 16;
  void* p = reinterpret_cast<void*>(syscall(SYS_mmap, nullptr, kBytes, PROT_READ | PROT_WRITE,
                                            MAP_PRIVATE | MAP_ANONYMOUS, -1, 0));
  ASSERT_NE(p, MAP_FAILED);
  static_cast<char*>(p)[kBytes - 1] = 1;
  EXPECT_EQ(syscall(SYS_munmap, p, kBytes), 0);
  // A futex wake with nobody waiting, as the C++ runtime's own waits make through syscall().
  int word = 0;
  EXPECT_EQ(syscall(SYS_futex, &word, 1 /* FUTEX_WAKE */, 1, nullptr, nullptr, 0), 0);
}

TEST_F(ThreadIdCacheTest, OffEveryCallGoesToTheKernel) {
  SetThreadIdCache(false);
  EXPECT_EQ(syscall(SYS_gettid), KernelThreadId());
  long other = 0;
  std::thread([&] { other = syscall(SYS_gettid); }).join();
  EXPECT_NE(other, KernelThreadId());
  EXPECT_GT(other, 0);
}

}  // namespace
}  // namespace flam::transport::fastdds
