#include "reward_service/motion/retarget.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "common/statistics.h"
#include "reward_service/motion/asf_amc.h"
#include "reward_service/motion/bvh.h"

namespace flam::reward_service {

namespace {

// One row per SMPL-X joint in kJointNames order. docs/motion_prior.md §5 gives the cgspeed table;
// the ASF bones are the same CMU skeleton (cgspeed was converted from it); CC_Base is Reallusion's.
// clang-format off
const RigTable kCgspeed{"cgspeed", 0.056444, true, 0.0, {{
    {"Hips"}, {"LeftUpLeg"}, {"RightUpLeg"}, {"Spine"}, {"LeftLeg"}, {"RightLeg"}, {"Spine1"},
    {"LeftFoot"}, {"RightFoot"}, {"Spine1", "Neck1", 0.5}, {"LeftToeBase"}, {"RightToeBase"},
    {"Neck1"}, {"Spine1", "LeftArm", 0.5}, {"Spine1", "RightArm", 0.5}, {"Head"}, {"LeftArm"},
    {"RightArm"}, {"LeftForeArm"}, {"RightForeArm"}, {"LeftHand"}, {"RightHand"}}}};
// The other cgspeed naming (the "Daz-friendly" release): same CMU skeleton, other bone names.
const RigTable kCgspeedDaz{"cgspeed_daz", 0.056444, true, 0.0, {{
    {"Hips"}, {"LeftHip"}, {"RightHip"}, {"Chest"}, {"LeftKnee"}, {"RightKnee"}, {"Chest2"},
    {"LeftAnkle"}, {"RightAnkle"}, {"Chest2", "Neck", 0.5}, {"LeftToe"}, {"RightToe"},
    {"Neck"}, {"Chest2", "LeftShoulder", 0.5}, {"Chest2", "RightShoulder", 0.5}, {"Head"},
    {"LeftShoulder"}, {"RightShoulder"}, {"LeftElbow"}, {"RightElbow"}, {"LeftWrist"},
    {"RightWrist"}}}};
const RigTable kCmuAsf{"cmu_asf", 0.056444, false, 0.0, {{
    {"root"}, {"lfemur"}, {"rfemur"}, {"upperback"}, {"ltibia"}, {"rtibia"}, {"thorax"},
    {"lfoot"}, {"rfoot"}, {"thorax", "upperneck", 0.5}, {"ltoes"}, {"rtoes"},
    {"upperneck"}, {"thorax", "lhumerus", 0.5}, {"thorax", "rhumerus", 0.5}, {"head"},
    {"lhumerus"}, {"rhumerus"}, {"lradius"}, {"rradius"}, {"lwrist"}, {"rwrist"}}}};
// The Reallusion retarget leans its upper body (hips' midpoint -> neck) 8.0 deg further forward
// than CMU's own skeleton in the same trials (mean over the 35 trials in both folders; subject 02
// ~3 deg, subject 05 ~11 deg). Turned back by 10 deg, the mean gap is 0.9 deg (mean |gap| 2.4).
const RigTable kIcloneCc{"iclone_cc", 0.01, false, 10.0, {{
    {"CC_Base_Hip"}, {"CC_Base_L_Thigh"}, {"CC_Base_R_Thigh"}, {"CC_Base_Waist"},
    {"CC_Base_L_Calf"}, {"CC_Base_R_Calf"}, {"CC_Base_Spine01"}, {"CC_Base_L_Foot"},
    {"CC_Base_R_Foot"}, {"CC_Base_Spine02"}, {"CC_Base_L_ToeBase"}, {"CC_Base_R_ToeBase"},
    {"CC_Base_NeckTwist01"}, {"CC_Base_L_Clavicle"}, {"CC_Base_R_Clavicle"}, {"CC_Base_Head"},
    {"CC_Base_L_Upperarm"}, {"CC_Base_R_Upperarm"}, {"CC_Base_L_Forearm"},
    {"CC_Base_R_Forearm"}, {"CC_Base_L_Hand"}, {"CC_Base_R_Hand"}}}};
// clang-format on

constexpr double kDegree = 3.14159265358979323846 / 180;
// Joints above the pelvis (spine1 and its descendants).
constexpr int kUpperBody[] = {kSpine1,     kSpine2,      kSpine3,       kNeck,          kHead,
                              kLeftCollar, kRightCollar, kLeftShoulder, kRightShoulder, kLeftElbow,
                              kRightElbow, kLeftWrist,   kRightWrist};

// How each joint's world rotation is solved from target positions.
enum class Twist { kRest, kSwing, kBend, kShoulderLine, kPelvis };
struct Rule {
  int child;  // primary direction: joint -> child (unused for kRest, kPelvis)
  Twist twist;
  Vec3 bend_rest;  // kBend: direction the child's bone leans when the joint flexes, at rest
};
// clang-format off
const std::array<Rule, kNumJoints> kRules = {{
    {-1, Twist::kPelvis, {}},                              // pelvis: hip line + spine
    {kLeftKnee, Twist::kBend, {-1, 0, 0}},                 // knee flexion moves the shank back
    {kRightKnee, Twist::kBend, {-1, 0, 0}},
    {kSpine2, Twist::kShoulderLine, {}},
    {kLeftAnkle, Twist::kSwing, {}}, {kRightAnkle, Twist::kSwing, {}},
    {kSpine3, Twist::kShoulderLine, {}},
    {kLeftFoot, Twist::kSwing, {}}, {kRightFoot, Twist::kSwing, {}},
    {kNeck, Twist::kShoulderLine, {}},
    {-1, Twist::kRest, {}}, {-1, Twist::kRest, {}},        // toes
    {kHead, Twist::kSwing, {}},
    {kLeftShoulder, Twist::kSwing, {}}, {kRightShoulder, Twist::kSwing, {}},
    {-1, Twist::kRest, {}},                                // head
    {kLeftElbow, Twist::kBend, {1, 0, 0}},                 // elbow flexion moves the forearm forward
    {kRightElbow, Twist::kBend, {1, 0, 0}},
    {kLeftWrist, Twist::kSwing, {}}, {kRightWrist, Twist::kSwing, {}},
    {-1, Twist::kRest, {}}, {-1, Twist::kRest, {}}}};      // wrists
// clang-format on

// Proper rotations taking the file's up axis onto +z (files are right-handed).
Vec3 ToZUp(const Vec3& p, char up_axis, double scale) {
  switch (up_axis) {
    case 'x':
      return Vec3{-p.z(), p.y(), p.x()} * scale;  // Ry(-90 deg)
    case 'X':
      return Vec3{p.z(), p.y(), -p.x()} * scale;  // -x up: Ry(+90 deg)
    case 'y':
      return Vec3{p.x(), -p.z(), p.y()} * scale;  // Rx(+90 deg)
    case 'Y':
      return Vec3{p.x(), p.z(), -p.y()} * scale;  // -y up: Rx(-90 deg)
    case 'Z':
      return Vec3{p.x(), -p.y(), -p.z()} * scale;  // -z up: Rx(180 deg)
    default:
      return p * scale;
  }
}

// The file's up axis ('x', 'y', 'z'; upper case for the negative direction), from where the head
// is relative to the pelvis on average: rigs differ (and some rotate their root node), so the
// table's axis is not trusted.
char DetectUpAxis(const SourceMotion& m, int pelvis, int head, size_t first) {
  Vec3 sum;
  for (size_t f = first; f < m.frames.size(); ++f) sum += m.frames[f][head] - m.frames[f][pelvis];
  int axis = 0;
  for (int k = 1; k < 3; ++k) {
    if (std::abs(sum[k]) > std::abs(sum[axis])) axis = k;
  }
  const char name = "xyz"[axis];
  return sum[axis] >= 0 ? name : static_cast<char>(std::toupper(name));
}

// World rotations of every joint given target joint positions.
void SolveRotations(const Skeleton& sk, const std::array<Vec3, kNumJoints>& p,
                    std::array<Mat3, kNumJoints>& g) {
  const auto& rest = sk.rest_positions();
  const Vec3 shoulder_line = p[kLeftShoulder] - p[kRightShoulder];
  const Vec3 shoulder_line_rest = rest[kLeftShoulder] - rest[kRightShoulder];
  for (int j = 0; j < kNumJoints; ++j) {
    const Rule& rule = kRules[j];
    const Mat3 parent = j == 0 ? Mat3::Identity() : g[kParents[j]];
    switch (rule.twist) {
      case Twist::kPelvis: {
        const Vec3 up = p[kSpine1] - (p[kLeftHip] + p[kRightHip]) * 0.5;
        g[j] = FrameFromTwoVectors(rest[kLeftHip] - rest[kRightHip], {0, 0, 1},
                                   p[kLeftHip] - p[kRightHip], up);
        break;
      }
      case Twist::kRest:
        g[j] = parent;
        break;
      case Twist::kSwing: {
        const Vec3 rest_dir = rest[rule.child] - rest[j];
        g[j] = MinimalRotation(parent * rest_dir, p[rule.child] - p[j]) * parent;
        break;
      }
      case Twist::kShoulderLine:
        g[j] = FrameFromTwoVectors(rest[rule.child] - rest[j], shoulder_line_rest,
                                   p[rule.child] - p[j], shoulder_line);
        break;
      case Twist::kBend: {
        const int c = rule.child, gc = kRules[c].child;
        const Vec3 u = Normalized(p[c] - p[j]);
        const Vec3 rest_dir = rest[c] - rest[j];
        const Mat3 swing = MinimalRotation(parent * rest_dir, u) * parent;
        const Vec3 fallback = swing * rule.bend_rest;
        const Vec3 lower = p[gc] - p[c];
        const Vec3 perp = lower - u * lower.dot(u);
        // Fully trust the bending plane from 25 deg of flexion; blend towards the parent's twist
        // as the limb straightens and the plane becomes undefined.
        const double s = std::clamp(perp.norm() / (lower.norm() * 0.42 + 1e-9), 0.0, 1.0);
        const Vec3 hint = Normalized(perp, fallback) * s + fallback * (1 - s);
        g[j] = FrameFromTwoVectors(rest_dir, rule.bend_rest, u, hint);
        break;
      }
    }
  }
}

}  // namespace

const std::vector<RigTable>& KnownRigs() {
  static const std::vector<RigTable> rigs = {kCgspeed, kCgspeedDaz, kIcloneCc, kCmuAsf};
  return rigs;
}

const RigTable* DetectRig(const SourceMotion& motion) {
  for (const auto& rig : KnownRigs()) {
    bool all = true;
    for (const auto& js : rig.joints) {
      if (motion.Find(std::string(js.a)) < 0 ||
          (!js.b.empty() && motion.Find(std::string(js.b)) < 0)) {
        all = false;
        break;
      }
    }
    if (all) return &rig;
  }
  return nullptr;
}

std::string TrialFromFileName(std::string_view stem) {
  const size_t us = stem.find('_');
  if (us == std::string_view::npos || us == 0 || us + 1 >= stem.size()) return "";
  const std::string_view a = stem.substr(0, us), b = stem.substr(us + 1);
  auto digits = [](std::string_view s) {
    return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return std::isdigit(c); });
  };
  if (!digits(a) || !digits(b)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%02d_%02d", std::stoi(std::string(a)), std::stoi(std::string(b)));
  return buf;
}

Clip Retarget(const SourceMotion& motion, const RigTable& rig, const Skeleton& skeleton) {
  std::array<int, kNumJoints> ia{}, ib{};
  for (int j = 0; j < kNumJoints; ++j) {
    ia[j] = motion.Find(std::string(rig.joints[j].a));
    ib[j] = rig.joints[j].b.empty() ? ia[j] : motion.Find(std::string(rig.joints[j].b));
    if (ia[j] < 0 || ib[j] < 0) {
      throw MocapError(motion.source + ": rig '" + std::string(rig.name) + "' needs joint '" +
                       std::string(ia[j] < 0 ? rig.joints[j].a : rig.joints[j].b) +
                       "', which the file does not have");
    }
  }
  const size_t first = rig.drop_first_frame ? 1 : 0;
  if (motion.frames.size() < first + 2) {
    throw MocapError(motion.source + ": too few frames (" + std::to_string(motion.frames.size()) +
                     ")");
  }
  const char up = DetectUpAxis(motion, ia[kPelvis], ia[kHead], first);
  auto target = [&](size_t f) {
    std::array<Vec3, kNumJoints> p;
    const auto& fr = motion.frames[f];
    for (int j = 0; j < kNumJoints; ++j) {
      const Vec3 a = fr[ia[j]], b = fr[ib[j]];
      p[j] = ToZUp(a + (b - a) * rig.joints[j].t, up, rig.metres_per_unit);
    }
    if (rig.thorax_lean_deg != 0) {
      // Turn everything above the pelvis back about the hip line through the hips' midpoint.
      const Vec3 centre = (p[kLeftHip] + p[kRightHip]) * 0.5;
      const Mat3 back = AxisAngle(p[kLeftHip] - p[kRightHip], -rig.thorax_lean_deg * kDegree);
      for (int j : kUpperBody) p[j] = centre + back * (p[j] - centre);
    }
    return p;
  };
  // Leg length ratio (thigh + shank, both sides, median over frames) scales the root trajectory.
  std::vector<double> legs;
  for (size_t f = first; f < motion.frames.size(); f += 10) {
    const auto p = target(f);
    legs.push_back((p[kLeftKnee] - p[kLeftHip]).norm() + (p[kLeftAnkle] - p[kLeftKnee]).norm() +
                   (p[kRightKnee] - p[kRightHip]).norm() + (p[kRightAnkle] - p[kRightKnee]).norm());
  }
  const double src_leg = common::Median(legs);
  const double our_leg = 2 * (skeleton.BoneLength(kLeftKnee) + skeleton.BoneLength(kLeftAnkle));
  if (!(src_leg > 1e-3)) throw MocapError(motion.source + ": degenerate legs (zero length)");
  const double root_scale = our_leg / src_leg;

  Clip clip;
  clip.fps = kControlRateHz;
  const double duration = static_cast<double>(motion.frames.size() - 1 - first) / motion.fps;
  const size_t n_out = static_cast<size_t>(std::floor(duration * kControlRateHz + 1e-9)) + 1;
  clip.frames.resize(n_out);
  std::array<Mat3, kNumJoints> global = Identities<kNumJoints>();
  for (size_t k = 0; k < n_out; ++k) {
    const double src_f =
        static_cast<double>(first) + static_cast<double>(k) / kControlRateHz * motion.fps;
    const size_t f0 = std::min(static_cast<size_t>(src_f), motion.frames.size() - 1);
    const size_t f1 = std::min(f0 + 1, motion.frames.size() - 1);
    const double w = src_f - static_cast<double>(f0);
    const auto p0 = target(f0), p1 = target(f1);
    std::array<Vec3, kNumJoints> p;
    for (int j = 0; j < kNumJoints; ++j) p[j] = p0[j] + (p1[j] - p0[j]) * w;
    SolveRotations(skeleton, p, global);
    Skeleton::LocalFromGlobal(global, clip.frames[k].local);
    clip.frames[k].root = p[kPelvis] * root_scale;
  }
  // Floor: the height at which the feet rest most of the time (5th percentile of the lowest foot
  // joint's height above its rest height).
  const auto states = ComputeStates(skeleton, clip);
  const auto& rest = skeleton.rest_positions();
  std::vector<double> lowest;
  lowest.reserve(states.size());
  for (const auto& s : states) {
    lowest.push_back(std::min({s.position[kLeftAnkle].z() - rest[kLeftAnkle].z(),
                               s.position[kRightAnkle].z() - rest[kRightAnkle].z(),
                               s.position[kLeftFoot].z() - rest[kLeftFoot].z(),
                               s.position[kRightFoot].z() - rest[kRightFoot].z()}));
  }
  const double floor = common::Percentile(lowest, 0.05);
  for (auto& fr : clip.frames) fr.root.z() -= floor;
  return clip;
}

Clip LoadClip(const std::filesystem::path& path, const Skeleton& skeleton) {
  SourceMotion motion;
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
  const std::string stem = path.stem().string();
  if (ext == ".bvh") {
    motion = ReadBvh(path);
  } else if (ext == ".amc") {
    const std::string subject = stem.substr(0, stem.find('_'));
    motion = ReadAsfAmc(path.parent_path() / (subject + ".asf"), path);
  } else {
    throw MocapError(path.string() + ": unknown mocap format '" + ext +
                     "' (expected .bvh or .amc)");
  }
  const RigTable* rig = DetectRig(motion);
  if (!rig) {
    std::string known;
    for (const auto& r : KnownRigs()) known += (known.empty() ? "" : ", ") + std::string(r.name);
    throw MocapError(path.string() +
                     ": no joint-name table matches this rig (known rigs: " + known + ")");
  }
  Clip clip = Retarget(motion, *rig, skeleton);
  clip.name = path.parent_path().filename().string() + "/" + stem;
  clip.trial = TrialFromFileName(stem);
  return clip;
}

}  // namespace flam::reward_service
