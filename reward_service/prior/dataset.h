// The training corpus: mocap clips retargeted to the skeleton, projected onto the joints the robot
// drives (robot_to_human.h), mirrored left/right, split into train and held-out by CMU trial (so a
// trial that appears in several source folders falls on one side only), and windows sampled from
// it.
#pragma once

#include <filesystem>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "common/config.h"
#include "reward_service/motion/clip.h"
#include "reward_service/prior/corruption.h"

namespace flam::reward_service {

struct CorpusConfig {
  // Folders under `mocap_dir` whose .bvh / .amc files are read (one rig table per file, detected),
  // in order of preference: with one_copy_per_trial, a trial already read from an earlier folder
  // is skipped (CMU's own ASF/AMC first, then the retargets).
  std::vector<std::string> folders = {"cmu_asfamc", "cmu_cgspeed", "iclone_cmu"};
  bool one_copy_per_trial = true;
  // Trials left out: subject 01's playground climbing and hanging is not ground-supported motion
  // (cmu_asfamc/README.md), so only its jumps (01_01) are kept.
  std::vector<std::string> exclude_trials = {"01_02", "01_03", "01_04", "01_05", "01_06",
                                             "01_07", "01_08", "01_09", "01_10", "01_11",
                                             "01_12", "01_13", "01_14"};
  // Held-out trials, never trained on, by motion type (the separation is reported per type).
  std::vector<std::string> heldout_walk = {"02_02", "03_02", "07_03", "07_11", "16_27", "131_02"};
  std::vector<std::string> heldout_run = {"16_53", "16_35", "09_03"};
  std::vector<std::string> heldout_sit = {"75_18"};
  std::vector<std::string> heldout_reach = {"02_06", "115_06"};
  std::vector<std::string> heldout_other = {"05_05", "06_04", "06_11"};
  bool mirror = true;
  double min_seconds = 0.5;  // shorter clips are skipped

  template <class V>
  void Visit(V& v) {
    v.Field("folders", folders,
            "mocap folders (relative to the mocap dir) to read, preferred first");
    v.Field("one_copy_per_trial", one_copy_per_trial,
            "read a CMU trial from the first folder that has it only");
    v.Field("exclude_trials", exclude_trials, "CMU trials (SS_TT) not used at all");
    v.Field("heldout_walk", heldout_walk, "held-out CMU trials (SS_TT): walks");
    v.Field("heldout_run", heldout_run, "held-out CMU trials: runs");
    v.Field("heldout_sit", heldout_sit, "held-out CMU trials: sitting");
    v.Field("heldout_reach", heldout_reach, "held-out CMU trials: bending and reaching");
    v.Field("heldout_other", heldout_other, "held-out CMU trials: anything else");
    v.Field("mirror", mirror, "add left/right mirrored copies of training clips");
    v.Field("min_seconds", min_seconds, "skip clips shorter than this (s)",
            common::Range<double>{0, 60});
  }
};

// The motion type of a held-out trial ("walk", "run", "sit", "reach", "other"), or "" when the
// trial is not held out.
std::string HeldoutType(const CorpusConfig& config, const std::string& trial);

struct Corpus {
  std::vector<Clip> train;              // mirrored copies included
  std::vector<Clip> heldout;            // not mirrored
  std::vector<std::string> skipped;     // "file: reason"
  std::vector<std::string> duplicates;  // files of trials already read from an earlier folder
};

// Reads every clip of the corpus. Files that fail to parse are skipped with their reason; an empty
// training set throws std::runtime_error.
Corpus LoadCorpus(const std::filesystem::path& mocap_dir, const CorpusConfig& config,
                  const Skeleton& skeleton);

// One training example: the clean window (target) and its corrupted copy (condition), both
// `frames` long (edge-padded after `valid` frames).
struct WindowPoses {
  std::vector<BodyPose> clean, corrupted;
  int valid = 0;
};

// Samples a window: clip chosen in proportion to its length, start uniform; with probability
// `p_short` the window is cut short at a random length (an episode's last segment).
void SampleWindow(const std::vector<Clip>& clips, int frames, double p_short, std::mt19937_64& rng,
                  WindowPoses& out);

// Encodes a window of poses into features (frames x kFeatureDim) in the canonical frame of
// `frame0_of` (the condition's first frame, as at inference), repeating frame valid-1 after
// `valid`.
void EncodeWindow(const Skeleton& skeleton, const std::vector<BodyPose>& poses, int valid,
                  const BodyState& frame0_of, std::span<float> out);

}  // namespace flam::reward_service
