#include "common/checksum.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace flam::common {
namespace {

TEST(ChecksumTest, IsFnv1a64) {
  // The FNV-1a 64-bit test vectors of the algorithm's authors (offset basis, "a", "foobar").
  EXPECT_EQ(Fnv1a64Of("", 0), 0xCBF29CE484222325ULL);
  EXPECT_EQ(Fnv1a64Of("a", 1), 0xAF63DC4C8601EC8CULL);
  EXPECT_EQ(Fnv1a64Of("foobar", 6), 0x85944171F73967E8ULL);
  Fnv1a64 parts;  // fed in pieces, the same
  parts.Add("foo", 3);
  parts.Add("bar", 3);
  EXPECT_EQ(parts.Value(), Fnv1a64Of("foobar", 6));
}

TEST(ChecksumTest, OfAFileIsThatOfItsBytesAndAMissingFileIsNamed) {
  const auto path = std::filesystem::path(testing::TempDir()) / "checksum_test.bin";
  const std::string bytes(100'000, 'x');
  std::ofstream(path, std::ios::binary) << bytes;
  uint64_t size = 0;
  EXPECT_EQ(Fnv1a64OfFile(path, &size), Fnv1a64Of(bytes.data(), bytes.size()));
  EXPECT_EQ(size, bytes.size());
  std::filesystem::remove(path);
  try {
    Fnv1a64OfFile(path);
    FAIL() << "a missing file was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("checksum_test.bin"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace flam::common
