// The process's setsockopt() (transport/fastdds/send_timeout_shortcut.h): the send or receive
// timeout the kernel refuses (microseconds out of range) is refused with the kernel's EDOM without
// entering it; every other call reaches the kernel unchanged; and the Fast DDS library binds to it.
#include "transport/fastdds/send_timeout_shortcut.h"

#include <dlfcn.h>
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <cerrno>
#include <string>

namespace flam::transport::fastdds {
namespace {

// What Fast DDS 2.9 passes before each datagram (strace: 0 s, ~8.6e10 us).
constexpr timeval kRefused{0, 86'000'000'000};

class SendTimeoutShortcutTest : public ::testing::Test {
 protected:
  void SetUp() override {
    SetSendTimeoutShortcut(true);
    fd_ = socket(AF_INET, SOCK_DGRAM, 0);
    ASSERT_GE(fd_, 0);
  }
  void TearDown() override {
    SetSendTimeoutShortcut(true);  // the transport's default
    close(fd_);
  }
  timeval SendTimeout() const {
    timeval tv{-1, -1};
    socklen_t length = sizeof(tv);
    EXPECT_EQ(getsockopt(fd_, SOL_SOCKET, SO_SNDTIMEO, &tv, &length), 0);
    return tv;
  }
  int fd_ = -1;
};

TEST_F(SendTimeoutShortcutTest, TheFastDdsLibraryBindsToThisSetsockopt) {
  EXPECT_TRUE(SendTimeoutShortcutInterposed());
  void* fastdds = dlopen("libfastrtps.so.2.9", RTLD_NOW | RTLD_NOLOAD);
  ASSERT_NE(fastdds, nullptr) << "this test links Fast DDS";
  Dl_info info{};
  ASSERT_NE(dladdr(dlsym(RTLD_DEFAULT, "setsockopt"), &info), 0);
  EXPECT_EQ(std::string(info.dli_fname).find("libc.so"), std::string::npos) << info.dli_fname;
  dlclose(fastdds);
}

TEST_F(SendTimeoutShortcutTest, TheKernelRefusesWhatTheShortcutRefuses) {
  SetSendTimeoutShortcut(false);
  errno = 0;
  EXPECT_EQ(setsockopt(fd_, SOL_SOCKET, SO_SNDTIMEO, &kRefused, sizeof(kRefused)), -1);
  EXPECT_EQ(errno, EDOM);
  const timeval negative{0, -1};
  errno = 0;
  EXPECT_EQ(setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &negative, sizeof(negative)), -1);
  EXPECT_EQ(errno, EDOM);
  EXPECT_EQ(SendTimeout().tv_sec, 0);
  EXPECT_EQ(SendTimeout().tv_usec, 0);
}

TEST_F(SendTimeoutShortcutTest, ARefusedTimeoutFailsWithEdomWithoutEnteringTheKernel) {
  errno = 0;
  EXPECT_EQ(setsockopt(fd_, SOL_SOCKET, SO_SNDTIMEO, &kRefused, sizeof(kRefused)), -1);
  EXPECT_EQ(errno, EDOM);
  EXPECT_EQ(SendTimeout().tv_sec, 0);  // unchanged, as when the kernel refuses it
  EXPECT_EQ(SendTimeout().tv_usec, 0);
  // On a descriptor that is no socket the kernel would answer EBADF: EDOM shows it was not asked.
  errno = 0;
  EXPECT_EQ(setsockopt(-1, SOL_SOCKET, SO_SNDTIMEO, &kRefused, sizeof(kRefused)), -1);
  EXPECT_EQ(errno, EDOM);
  SetSendTimeoutShortcut(false);
  errno = 0;
  EXPECT_EQ(setsockopt(-1, SOL_SOCKET, SO_SNDTIMEO, &kRefused, sizeof(kRefused)), -1);
  EXPECT_EQ(errno, EBADF) << "with the shortcut off every call reaches the kernel";
}

TEST_F(SendTimeoutShortcutTest, EveryOtherCallReachesTheKernel) {
  const timeval valid{1, 500'000};
  ASSERT_EQ(setsockopt(fd_, SOL_SOCKET, SO_SNDTIMEO, &valid, sizeof(valid)), 0);
  EXPECT_EQ(SendTimeout().tv_sec, 1);
  EXPECT_EQ(SendTimeout().tv_usec, 500'000);
  errno = 0;
  EXPECT_EQ(setsockopt(-1, SOL_SOCKET, SO_SNDTIMEO, &valid, sizeof(valid)), -1);
  EXPECT_EQ(errno, EBADF);
  const int size = 1 << 16;
  ASSERT_EQ(setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &size, sizeof(size)), 0);
  int got = 0;
  socklen_t length = sizeof(got);
  ASSERT_EQ(getsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &got, &length), 0);
  EXPECT_GE(got, size);  // the kernel doubles what it is given
  // A timeout of another size is the kernel's to judge (EINVAL for a short one).
  const int short_value = 5;
  errno = 0;
  EXPECT_EQ(setsockopt(fd_, SOL_SOCKET, SO_SNDTIMEO, &short_value, sizeof(short_value)), -1);
  EXPECT_EQ(errno, EINVAL);
}

}  // namespace
}  // namespace flam::transport::fastdds
