// Helpers shared by the reward-service tests.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace flam::reward_service::testing {

// ../shared (FLAM_SHARED_DIR, set by ctest; else <repo>/../shared); empty when absent.
inline std::filesystem::path SharedDir() {
  const char* env = std::getenv("FLAM_SHARED_DIR");
  std::filesystem::path p =
      env ? env : std::filesystem::path(FLAM_TEST_SOURCE_DIR) / ".." / "shared";
  return std::filesystem::exists(p / "mocap") ? p : std::filesystem::path();
}

#define FLAM_REQUIRE_SHARED(dir)                                 \
  const auto dir = ::flam::reward_service::testing::SharedDir(); \
  if (dir.empty()) GTEST_SKIP() << "shared reference data (FLAM_SHARED_DIR) is absent"

}  // namespace flam::reward_service::testing
