#include "reward_service/motion/asf_amc.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

namespace flam::reward_service {

namespace {

struct AsfBone {
  std::string name;
  int parent = -1;
  Vec3 direction;
  double length = 0;
  Mat3 axis = Mat3::Identity();  // C
  std::vector<int> dofs;         // 0..2 rotation about x,y,z; 3..5 translation x,y,z
};

Mat3 EulerInOrder(const std::string& order, const Vec3& deg_angles, const std::string& where) {
  // "XYZ": rotate about X first, then Y, then Z (fixed axes): R = Rz * Ry * Rx.
  if (order.size() != 3) throw MocapError(where + ": bad rotation order '" + order + "'");
  const double d = std::numbers::pi / 180.0;
  Mat3 r = Mat3::Identity();
  for (char c : order) {
    Mat3 step;
    switch (std::toupper(static_cast<unsigned char>(c))) {
      case 'X':
        step = RotX(deg_angles.x() * d);
        break;
      case 'Y':
        step = RotY(deg_angles.y() * d);
        break;
      case 'Z':
        step = RotZ(deg_angles.z() * d);
        break;
      default:
        throw MocapError(std::string(where).append(": bad rotation order '").append(order) + "'");
    }
    r = step * r;
  }
  return r;
}

std::string Clean(std::string line) {
  line.erase(std::remove(line.begin(), line.end(), '\r'), line.end());
  return line;
}

int DofIndex(const std::string& dof) {
  static const std::map<std::string, int> dofs_by_name = {{"rx", 0}, {"ry", 1}, {"rz", 2},
                                                          {"tx", 3}, {"ty", 4}, {"tz", 5}};
  std::string lower = dof;
  std::transform(lower.begin(), lower.end(), lower.begin(), ::tolower);
  auto it = dofs_by_name.find(lower);
  return it == dofs_by_name.end() ? -1 : it->second;
}

}  // namespace

SourceMotion ReadAsfAmc(const std::filesystem::path& asf, const std::filesystem::path& amc,
                        double fps) {
  std::ifstream in(asf);
  if (!in) throw MocapError("cannot open ASF file '" + asf.string() + "'");
  std::vector<AsfBone> bones;  // bones[0] is the root
  AsfBone root;
  root.name = "root";
  std::vector<int> root_dofs;
  std::string root_axis_order = "XYZ";
  Vec3 root_orientation;
  std::string section, line;
  int line_no = 0;
  AsfBone current;
  bool in_bone = false;
  std::vector<std::pair<std::string, std::vector<std::string>>> hierarchy;
  auto where = [&] { return asf.string() + ":" + std::to_string(line_no); };
  while (std::getline(in, line)) {
    ++line_no;
    line = Clean(line);
    std::istringstream ls(line);
    std::string key;
    if (!(ls >> key) || key[0] == '#') continue;
    if (key[0] == ':') {
      section = key;
      if (section == ":version" || section == ":name" || section == ":documentation") continue;
      continue;
    }
    if (section == ":root") {
      if (key == "order") {
        std::string d;
        while (ls >> d) root_dofs.push_back(DofIndex(d));
      } else if (key == "axis") {
        ls >> root_axis_order;
      } else if (key == "orientation") {
        ls >> root_orientation.x() >> root_orientation.y() >> root_orientation.z();
      }
    } else if (section == ":bonedata") {
      if (key == "begin") {
        current = AsfBone();
        in_bone = true;
      } else if (key == "end") {
        if (!in_bone || current.name.empty()) throw MocapError(where() + ": bone without a name");
        bones.push_back(current);
        in_bone = false;
      } else if (key == "name") {
        ls >> current.name;
      } else if (key == "direction") {
        ls >> current.direction.x() >> current.direction.y() >> current.direction.z();
      } else if (key == "length") {
        ls >> current.length;
      } else if (key == "axis") {
        Vec3 a;
        std::string order;
        if (!(ls >> a.x() >> a.y() >> a.z() >> order))
          throw MocapError(where() + ": bad axis line");
        current.axis = EulerInOrder(order, a, where());
      } else if (key == "dof") {
        std::string d;
        while (ls >> d) {
          const int k = DofIndex(d);
          if (k < 0) throw MocapError(where() + ": unknown dof '" + d + "'");
          current.dofs.push_back(k);
        }
      }
    } else if (section == ":hierarchy") {
      if (key == "begin" || key == "end") continue;
      std::vector<std::string> children;
      std::string c;
      while (ls >> c) children.push_back(c);
      hierarchy.emplace_back(key, children);
    }
  }
  if (bones.empty()) throw MocapError(asf.string() + ": no :bonedata bones (not an ASF file?)");

  // Order: root first, then bones in hierarchy order (parents before children).
  std::map<std::string, int> bone_index;
  for (size_t i = 0; i < bones.size(); ++i) bone_index[bones[i].name] = static_cast<int>(i);
  std::vector<AsfBone> ordered = {root};
  std::map<std::string, int> out_index = {{"root", 0}};
  for (const auto& [parent, children] : hierarchy) {
    auto pit = out_index.find(parent);
    if (pit == out_index.end()) {
      throw MocapError(asf.string() + ": hierarchy names parent '" + parent +
                       "' before it is placed");
    }
    for (const auto& c : children) {
      auto bit = bone_index.find(c);
      if (bit == bone_index.end()) {
        throw MocapError(asf.string() + ": hierarchy names unknown bone '" + c + "'");
      }
      AsfBone b = bones[bit->second];
      b.parent = pit->second;
      out_index[c] = static_cast<int>(ordered.size());
      ordered.push_back(b);
    }
  }
  if (ordered.size() != bones.size() + 1) {
    throw MocapError(asf.string() + ": " + std::to_string(bones.size() + 1 - ordered.size()) +
                     " bones are not reachable from the root in :hierarchy");
  }
  ordered[0].axis = EulerInOrder(root_axis_order, root_orientation, asf.string());

  // Motion.
  std::ifstream min(amc);
  if (!min) throw MocapError("cannot open AMC file '" + amc.string() + "'");
  SourceMotion m;
  m.source = amc.string();
  m.fps = fps;
  for (const auto& b : ordered) {
    m.joints.push_back(b.name);
    m.parents.push_back(b.parent);
  }
  const size_t n = ordered.size();
  std::vector<std::vector<double>> values(n);
  line_no = 0;
  bool have_frame = false;
  const double deg = std::numbers::pi / 180.0;
  auto emit = [&]() {
    std::vector<Mat3> global(n);
    std::vector<Vec3> start(n), pos(n);
    for (size_t i = 0; i < n; ++i) {
      const auto& b = ordered[i];
      Mat3 motion = Mat3::Identity();
      Vec3 translation;
      const auto& dofs = i == 0 ? root_dofs : b.dofs;
      const auto& v = values[i];
      if (v.size() != dofs.size() && !(v.empty() && i != 0)) {
        throw MocapError(amc.string() + ":" + std::to_string(line_no) + ": bone '" + b.name +
                         "' has " + std::to_string(v.size()) + " values, the ASF declares " +
                         std::to_string(dofs.size()));
      }
      for (size_t k = 0; k < v.size(); ++k) {
        switch (dofs[k]) {
          case 0:
            motion = RotX(v[k] * deg) * motion;
            break;
          case 1:
            motion = RotY(v[k] * deg) * motion;
            break;
          case 2:
            motion = RotZ(v[k] * deg) * motion;
            break;
          case 3:
            translation.x() = v[k];
            break;
          case 4:
            translation.y() = v[k];
            break;
          case 5:
            translation.z() = v[k];
            break;
          default:
            throw MocapError(amc.string() + ": root dof order is invalid");
        }
      }
      const Mat3 local = b.axis * motion * b.axis.transpose();
      if (i == 0) {
        global[0] = local;
        start[0] = translation;
        pos[0] = translation;
      } else {
        global[i] = global[b.parent] * local;
        start[i] = pos[b.parent];
        pos[i] = start[i] + global[i] * (Normalized(b.direction, {0, 0, 0}) * b.length);
      }
    }
    m.frames.push_back(start);  // joint positions: where each bone starts
  };
  while (std::getline(min, line)) {
    ++line_no;
    line = Clean(line);
    std::istringstream ls(line);
    std::string key;
    if (!(ls >> key) || key[0] == '#' || key[0] == ':') continue;
    if (std::all_of(key.begin(), key.end(), ::isdigit)) {
      if (have_frame) emit();
      have_frame = true;
      for (auto& v : values) v.clear();
      continue;
    }
    auto it = out_index.find(key);
    if (it == out_index.end()) {
      throw MocapError(amc.string() + ":" + std::to_string(line_no) + ": unknown bone '" + key +
                       "' (wrong ASF for this AMC?)");
    }
    auto& v = values[it->second];
    double x;
    while (ls >> x) v.push_back(x);
  }
  if (have_frame) emit();
  if (m.frames.empty()) throw MocapError(amc.string() + ": no frames");
  return m;
}

}  // namespace flam::reward_service
