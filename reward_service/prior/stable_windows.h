// Stable motion the mocap lacks, as clean training targets for the prior and as test postures for
// the reward (docs/reward.md, "Training data"):
//  - kinematic H1 postures: upright, feet flat on the floor, inside human-plausible parts of the
//    H1's joint ranges (knees bent, forearms forward, arms raised, torso turned), held still,
//    moving from one to another, or swinging gently, mapped onto the human skeleton by F_M;
//  - mocap windows held still from a random frame (a body that stops), and with the elbows bent
//    (forearms forward, as the H1 holds them).
// Randomness comes from the caller's generator only.
#pragma once

#include <random>
#include <span>
#include <vector>

#include "common/config.h"
#include "idl/robot_pose.h"
#include "reward_service/mapping/robot_to_human.h"
#include "reward_service/motion/clip.h"

namespace flam::reward_service {

using RobotPose = std::array<float, msg::kRobotPoseDim>;

// The Humanoid-Bench H1 keyframe (docs/humanoid_bench.md §8, the stand scene's qpos0): base
// (0, 0, 0.98) upright, hip pitch -0.4, knee 0.8, ankle -0.4, every other joint 0 (arms hanging,
// forearms forward).
RobotPose H1Keyframe();

// A random upright H1 posture with both feet flat (ankle pitch = -(hip pitch + knee) with small
// hip roll and yaw) and the lower foot on the floor; base yaw uniform. Sampled ranges (rad): knee
// [0, 1.3], hip pitch -knee/2 +- 0.25, hip roll +-0.12, hip yaw +-0.25, torso +-0.7, shoulder
// pitch [-1.8, 0.6], shoulder roll [-0.2, 1.3] outwards, shoulder yaw +-0.9, elbow [-1.2, 1.45]
// (1.57 is a straight arm).
RobotPose RandomUprightPosture(std::mt19937_64& rng);

// A random sitting H1 posture (on a chair, as Humanoid-Bench's sit tasks): hips and knees bent to
// [1.2, 1.75] rad each, the shanks near vertical (ankle = -(hip pitch + knee), feet flat), the
// torso upright, the arms as in RandomUprightPosture.
RobotPose RandomSittingPosture(std::mt19937_64& rng);

// Sets the base height of `pose` so that its lower foot (ankle or toe, mapped) touches the floor.
void PutFeetOnFloor(const RobotToHuman& mapping, RobotPose& pose);

struct StableWindowsConfig {
  double p_h1 = 0.25;        // share of training windows that are kinematic H1 motion
  double p_freeze = 0.1;     // mocap windows held still from a random frame on
  double p_forearms = 0.15;  // mocap windows with the elbows bent to 50-110 deg
  double p_sit = 0.2;        // H1 windows that sit (on a chair, as the sit tasks)

  template <class V>
  void Visit(V& v) {
    v.Field("p_h1", p_h1, "share of windows that are kinematic H1 postures and motions",
            common::Range<double>{0, 1});
    v.Field("p_freeze", p_freeze, "share of mocap windows held still from a random frame",
            common::Range<double>{0, 1});
    v.Field("p_forearms", p_forearms, "share of mocap windows with the elbows bent forward",
            common::Range<double>{0, 1});
    v.Field("p_sit", p_sit, "share of H1 windows that sit, stand up or sit down",
            common::Range<double>{0, 1});
  }
};

// A window of `frames` poses of kinematic H1 motion on the human skeleton: one posture held (40%),
// a smooth move between two (40%), or gentle swings of arms and knees about one (20%), the feet
// kept on the floor in every frame. Postures are upright; with probability p_sit the first is
// sitting (and a move may stand up from it or sit down into it).
void SampleH1Window(const RobotToHuman& mapping, int frames, double p_sit, std::mt19937_64& rng,
                    std::vector<BodyPose>& out);

// Holds frame `from` of the first `valid` frames until the end of the window.
void FreezeFrom(std::vector<BodyPose>& window, int from, int valid);

// Bends both elbows to a flexion drawn from [50, 110] deg (each its own), about their flexion axes,
// in the first `valid` frames.
void BendElbows(std::vector<BodyPose>& window, int valid, std::mt19937_64& rng);

}  // namespace flam::reward_service
