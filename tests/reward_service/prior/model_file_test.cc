#include "reward_service/prior/model_file.h"

#include <gtest/gtest.h>

#include <fstream>

#include "common/data_path.h"
#include "reward_service/prior/motion_prior.h"
#include "tests/reward_service/tiny_prior.h"

namespace flam::reward_service {
namespace {

std::filesystem::path Temp(const char* name) {
  return std::filesystem::temp_directory_path() / name;
}

std::string ErrorOf(const std::filesystem::path& p) {
  try {
    ReadModelFile(p);
  } catch (const ModelFileError& e) {
    return e.what();
  }
  return "";
}

TEST(ModelFile, RoundTripsEverything) {
  const PriorModelData m = testing::TinyPrior();
  WriteModelFile(Temp("flam_tiny.flamprior"), m);
  const PriorModelData r = ReadModelFile(Temp("flam_tiny.flamprior"));
  EXPECT_EQ(r.version, "tiny-test");
  EXPECT_EQ(r.network.d_model, 16);
  EXPECT_EQ(r.diffusion.sample_steps, 3);
  EXPECT_EQ(r.std, m.std);
  ASSERT_EQ(r.tensors.size(), m.tensors.size());
  for (size_t i = 0; i < r.tensors.size(); ++i) {
    EXPECT_EQ(r.tensors[i].name, m.tensors[i].name);
    EXPECT_EQ(r.tensors[i].data, m.tensors[i].data);
  }
  EXPECT_NEAR(r.rest[kHead].z(), m.rest[kHead].z(), 1e-12);
}

TEST(ModelFile, TruncatedForeignAndCorruptFilesGiveClearErrors) {
  WriteModelFile(Temp("flam_tiny.flamprior"), testing::TinyPrior());
  std::ifstream in(Temp("flam_tiny.flamprior"), std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ofstream(Temp("flam_truncated.flamprior"), std::ios::binary)
      << bytes.substr(0, bytes.size() - 100);
  EXPECT_NE(ErrorOf(Temp("flam_truncated.flamprior")).find("truncated"), std::string::npos);
  std::ofstream(Temp("flam_header_cut.flamprior"), std::ios::binary) << bytes.substr(0, 40);
  EXPECT_NE(ErrorOf(Temp("flam_header_cut.flamprior")).find("truncated"), std::string::npos);
  std::ofstream(Temp("flam_foreign.flamprior"), std::ios::binary) << "PK\x03\x04 a zip, not ours";
  EXPECT_NE(ErrorOf(Temp("flam_foreign.flamprior")).find("not a FLAM motion prior"),
            std::string::npos);
  std::string flipped = bytes;
  flipped[flipped.size() - 200] ^= 0x40;
  std::ofstream(Temp("flam_corrupt.flamprior"), std::ios::binary) << flipped;
  EXPECT_NE(ErrorOf(Temp("flam_corrupt.flamprior")).find("checksum"), std::string::npos);
  EXPECT_NE(ErrorOf(Temp("flam_missing.flamprior")).find("cannot open"), std::string::npos);
}

TEST(ModelFile, TheDefaultModelLoadsAndFitsTheBudget) {
  const auto path = common::FindDataFile(kDefaultPriorFile);
  EXPECT_LE(std::filesystem::file_size(path), 20u << 20);  // the committed file stays <= 20 MB
  auto prior = MotionPrior::Load({});
  EXPECT_LE(prior->parameter_count(), 5'000'000);  // <= 5M parameters
  EXPECT_LE(prior->sample_steps(), 10);            // default <= 10 DDIM steps
  EXPECT_EQ(prior->frames(), 145);                 // paper Table I: l_s
  EXPECT_FALSE(prior->version().empty());
}

}  // namespace
}  // namespace flam::reward_service
