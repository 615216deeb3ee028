#include "reward_service/motion/retarget.h"

#include <gtest/gtest.h>

#include <fstream>

#include "reward_service/motion/bvh.h"
#include "tests/reward_service/test_util.h"

namespace flam::reward_service {
namespace {

struct Stats {
  double pelvis_z = 0, head_above_pelvis = 0, toes_forward = 0;
};
Stats Measure(const Skeleton& sk, const Clip& clip) {
  Stats s;
  const auto states = ComputeStates(sk, clip);
  for (const auto& st : states) {
    s.pelvis_z += st.position[kPelvis].z();
    s.head_above_pelvis += st.position[kHead].z() - st.position[kPelvis].z();
    s.toes_forward +=
        Normalized(st.position[kLeftFoot] - st.position[kLeftAnkle]).dot(st.global[kPelvis].col(0));
  }
  const double n = static_cast<double>(states.size());
  return {s.pelvis_z / n, s.head_above_pelvis / n, s.toes_forward / n};
}

TEST(Retarget, WalksFromEveryRigBecomeUprightWalksOnTheSkeleton) {
  FLAM_REQUIRE_SHARED(shared);
  const Skeleton sk = Skeleton::Winter(1.78);
  for (const char* file : {"iclone_cmu/002_01.bvh", "cmu_asfamc/02_01.amc", "cmu_cgspeed/16_27.bvh",
                           "cmu_cgspeed/131_02.bvh"}) {
    const Clip clip = LoadClip(shared / "mocap" / file, sk);
    const Stats s = Measure(sk, clip);
    EXPECT_NEAR(s.pelvis_z, 0.585 * 1.78, 0.08) << file;  // standing height of the pelvis
    EXPECT_GT(s.head_above_pelvis, 0.5) << file;
    EXPECT_GT(s.toes_forward, 0.5) << file;  // feet point the way the pelvis faces
    EXPECT_EQ(clip.fps, 50);
  }
}

TEST(Retarget, TheSameTrialInTwoRigsGivesTheSameMotion) {
  FLAM_REQUIRE_SHARED(shared);
  const Skeleton sk = Skeleton::Winter(1.78);
  // CMU 02_06 exists as a Reallusion retarget (60 fps, cm, z up) and as ASF/AMC (120 fps, y up).
  const Clip a = LoadClip(shared / "mocap/iclone_cmu/002_06.bvh", sk);
  const Clip b = LoadClip(shared / "mocap/cmu_asfamc/02_06.amc", sk);
  EXPECT_EQ(a.trial, "02_06");
  EXPECT_EQ(b.trial, "02_06");
  ASSERT_NEAR(static_cast<double>(a.frames.size()), static_cast<double>(b.frames.size()), 3);
  const auto sa = ComputeStates(sk, a), sb = ComputeStates(sk, b);
  double knee = 0;
  for (size_t f = 0; f < std::min(sa.size(), sb.size()); ++f) {
    knee += std::abs(RotationAngleBetween(sa[f].global[kLeftHip], sa[f].global[kLeftKnee]) -
                     RotationAngleBetween(sb[f].global[kLeftHip], sb[f].global[kLeftKnee]));
  }
  EXPECT_LT(knee / static_cast<double>(sa.size()), 0.12);  // mean knee-angle gap < 7 deg
}

TEST(Retarget, MirroringSwapsSidesAndReflectsTheBody) {
  const Skeleton sk = Skeleton::Winter(1.78);
  Clip c;
  c.frames.resize(1);
  c.frames[0].root = {0.1, 0.2, 1.0};
  c.frames[0].local[kLeftShoulder] = RotX(-1.2);
  const Clip m = Mirror(c);
  const auto s = ComputeStates(sk, c)[0], t = ComputeStates(sk, m)[0];
  for (int j = 0; j < kNumJoints; ++j) {
    EXPECT_NEAR(s.position[j].y(), -t.position[kMirrorJoint[j]].y(), 1e-12);
    EXPECT_NEAR(s.position[j].z(), t.position[kMirrorJoint[j]].z(), 1e-12);
  }
}

TEST(Retarget, NamesTheFileAndTheProblemForBadMocap) {
  const auto dir = std::filesystem::temp_directory_path();
  const auto write = [&](const char* name, const char* text) {
    const auto p = dir / name;
    std::ofstream(p) << text;
    return p;
  };
  const char* kHierarchy =
      "HIERARCHY\nROOT A\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation "
      "Yrotation Xrotation\n JOINT B\n {\n  OFFSET 0 1 0\n  CHANNELS 3 Zrotation Yrotation "
      "Xrotation\n  End Site\n  {\n   OFFSET 0 1 0\n  }\n }\n}\n";
  const auto truncated = write("flam_truncated.bvh",
                               (std::string(kHierarchy) + "MOTION\nFrames: 3\nFrame Time: 0.01\n"
                                                          "0 0 0 0 0 0 0 0 0\n0 0 0 0 0 0 0 0 0\n")
                                   .c_str());
  try {
    ReadBvh(truncated);
    FAIL();
  } catch (const MocapError& e) {
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
  const auto foreign = write("flam_foreign_rig.bvh",
                             (std::string(kHierarchy) + "MOTION\nFrames: 2\nFrame Time: 0.01\n"
                                                        "0 0 0 0 0 0 0 0 0\n0 0 0 0 0 0 0 0 0\n")
                                 .c_str());
  EXPECT_EQ(ReadBvh(foreign).frames.size(), 2u);
  try {
    LoadClip(foreign, Skeleton::Winter(1.78));
    FAIL();
  } catch (const MocapError& e) {
    EXPECT_NE(std::string(e.what()).find("no joint-name table"), std::string::npos) << e.what();
  }
  const auto garbage = write("flam_garbage.bvh", "HIERARCHY\nROOT A\n{\n OFFSET 0 zero 0\n}\n");
  EXPECT_THROW(ReadBvh(garbage), MocapError);
  EXPECT_THROW(LoadClip(dir / "clip.fbx", Skeleton::Winter(1.78)), MocapError);
}

TEST(Retarget, TrialIdsAreTheSameInEveryFolder) {
  EXPECT_EQ(TrialFromFileName("002_01"), "02_01");
  EXPECT_EQ(TrialFromFileName("02_01"), "02_01");
  EXPECT_EQ(TrialFromFileName("131_02"), "131_02");
  EXPECT_EQ(TrialFromFileName("walk"), "");
}

}  // namespace
}  // namespace flam::reward_service
