#include "learner/service/checkpoint_store.h"

#include <gtest/gtest.h>

#include <cinttypes>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "common/checksum.h"
#include "tests/learner/service/test_dir.h"

namespace flam::learner {
namespace {

namespace fs = std::filesystem;

class CheckpointStoreTest : public ::testing::Test {
 protected:
  static void WriteFile(const fs::path& dir, const std::string& text) {
    std::ofstream(dir / "state.txt") << text;
  }
  static std::string ReadFile(const fs::path& dir) {
    std::ifstream in(dir / "state.txt");
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  flam::testing::TestDir tmp_{"flam-ckpt"};
  const fs::path dir_ = tmp_.path() / "run";
};

TEST_F(CheckpointStoreTest, NumbersCheckpointsAndKeepsTheNewest) {
  CheckpointStore store(dir_, /*keep=*/2);
  EXPECT_FALSE(store.Newest().has_value());
  for (int i = 1; i <= 3; ++i) {
    const fs::path written =
        store.Write([&](const fs::path& tmp) { WriteFile(tmp, std::to_string(i)); });
    EXPECT_EQ(written.filename().string(), "checkpoint-00000" + std::to_string(i));
  }
  ASSERT_TRUE(store.Newest().has_value());
  EXPECT_EQ(ReadFile(*store.Newest()), "3");
  EXPECT_FALSE(fs::exists(dir_ / "checkpoints" / "checkpoint-000001"));
  EXPECT_TRUE(fs::exists(dir_ / "checkpoints" / "checkpoint-000002"));
}

TEST_F(CheckpointStoreTest, AFailedWriteLeavesTheNewestCheckpointAsItWas) {
  CheckpointStore store(dir_, 2);
  store.Write([](const fs::path& tmp) { WriteFile(tmp, "good"); });
  EXPECT_THROW(store.Write([](const fs::path& tmp) {
    WriteFile(tmp, "half");
    throw std::runtime_error("disk full");
  }),
               std::runtime_error);
  EXPECT_EQ(ReadFile(*store.Newest()), "good");
  size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(store.dir())) ++entries;
  EXPECT_EQ(entries, 1u) << "no temporary directory is left behind";
}

TEST_F(CheckpointStoreTest, AnInterruptedWriteIsNeverTheNewest) {
  fs::create_directories(dir_ / "checkpoints" / "checkpoint-000007.tmp");
  CheckpointStore store(dir_, 2);
  EXPECT_FALSE(store.Newest().has_value());
  EXPECT_EQ(store.Write([](const fs::path& tmp) { WriteFile(tmp, "x"); }).filename().string(),
            "checkpoint-000001");
  EXPECT_FALSE(fs::exists(dir_ / "checkpoints" / "checkpoint-000007.tmp"));
}

TEST_F(CheckpointStoreTest, ADamagedNewestCheckpointIsSkippedForTheNewestIntactOne) {
  CheckpointStore store(dir_, 3);
  store.Write([](const fs::path& tmp) { WriteFile(tmp, "first state"); });
  const fs::path second = store.Write([](const fs::path& tmp) { WriteFile(tmp, "second state"); });
  EXPECT_EQ(CheckpointStore::Verify(second), std::nullopt);
  EXPECT_EQ(*store.NewestIntact(), second);
  {
    // One byte changed in place (same size).
    std::fstream f(second / "state.txt", std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(3);
    f.put('X');
  }
  ASSERT_TRUE(CheckpointStore::Verify(second).has_value());
  EXPECT_NE(CheckpointStore::Verify(second)->find("state.txt does not match its checksum"),
            std::string::npos);
  ASSERT_TRUE(store.NewestIntact().has_value());
  EXPECT_EQ(ReadFile(*store.NewestIntact()), "first state");
  EXPECT_EQ(*store.Newest(), second) << "damaged, but still the newest complete directory";
}

// Found by tests/fuzz/checkpoint_fuzzer: a manifest line naming "state.txt\0/x" verified, the OS
// seeing "state.txt". A manifest vouches only for plain file names of its own directory.
TEST_F(CheckpointStoreTest, AManifestNamingAPathOrANulIsRefused) {
  CheckpointStore store(dir_, 2);
  const fs::path good = store.Write([](const fs::path& tmp) { WriteFile(tmp, "x"); });
  std::ifstream in(good / kCheckpointManifest);
  const std::string manifest(std::istreambuf_iterator<char>(in), {});
  const std::string line = manifest.substr(0, manifest.find('\n'));  // "<sum> <size> state.txt"
  std::ofstream(tmp_.path() / "outside.txt") << "x";
  const std::string sum = line.substr(0, line.find(' '));
  for (const std::string& name :
       {std::string("state.txt\0/x", 11), std::string("../../outside.txt"),
        (tmp_.path() / "outside.txt").string()}) {
    std::string body = sum;
    body.append(" 1 ").append(name).append("\n");
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016" PRIx64, common::Fnv1a64Of(body.data(), body.size()));
    std::ofstream(good / kCheckpointManifest, std::ios::trunc)
        << body << "manifest " << hex << "\n";
    const auto why = CheckpointStore::Verify(good);
    ASSERT_TRUE(why.has_value()) << name;
    EXPECT_NE(why->find("not a file name of the checkpoint directory"), std::string::npos) << *why;
  }
}

TEST_F(CheckpointStoreTest, TruncatedEmptyOrEditedCheckpointsFailVerification) {
  CheckpointStore store(dir_, 5);
  const fs::path good = store.Write([](const fs::path& tmp) { WriteFile(tmp, "0123456789"); });
  const fs::path truncated = store.Write([](const fs::path& tmp) { WriteFile(tmp, "0123456789"); });
  fs::resize_file(truncated / "state.txt", 4);
  EXPECT_NE(CheckpointStore::Verify(truncated)->find("has 4 bytes"), std::string::npos);
  const fs::path edited = store.Write([](const fs::path& tmp) { WriteFile(tmp, "0123456789"); });
  {
    std::ofstream m(edited / kCheckpointManifest, std::ios::app);
    m << "0000000000000000 1 extra\n";
  }
  EXPECT_NE(CheckpointStore::Verify(edited)->find("MANIFEST"), std::string::npos);
  fs::create_directories(dir_ / "checkpoints" / "checkpoint-000009");  // empty
  EXPECT_EQ(*CheckpointStore::Verify(dir_ / "checkpoints" / "checkpoint-000009"), "no MANIFEST");
  EXPECT_EQ(*store.NewestIntact(), good);
}

}  // namespace
}  // namespace flam::learner
