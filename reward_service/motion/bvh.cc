#include "reward_service/motion/bvh.h"

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

namespace flam::reward_service {

int SourceMotion::Find(const std::string& name) const {
  for (size_t i = 0; i < joints.size(); ++i) {
    if (joints[i] == name) return static_cast<int>(i);
  }
  return -1;
}

namespace {

enum class Channel { kXpos, kYpos, kZpos, kXrot, kYrot, kZrot };

struct BvhJoint {
  std::string name;
  int parent = -1;
  Vec3 offset;
  std::vector<Channel> channels;
};

class Tokenizer {
 public:
  Tokenizer(std::istream& in, std::string file) : in_(in), file_(std::move(file)) {}
  bool Next(std::string& tok) {
    while (true) {
      if (line_stream_ >> tok) return true;
      std::string line;
      if (!std::getline(in_, line)) return false;
      ++line_no_;
      line_stream_.clear();
      line_stream_.str(line);
    }
  }
  std::string Expect() {
    std::string t;
    if (!Next(t)) Fail("unexpected end of file");
    return t;
  }
  double Number() {
    const std::string t = Expect();
    try {
      size_t used = 0;
      const double v = std::stod(t, &used);
      if (used != t.size()) throw std::invalid_argument(t);
      return v;
    } catch (const std::exception&) {
      Fail("expected a number, got '" + t + "'");
    }
  }
  [[noreturn]] void Fail(const std::string& what) const {
    throw MocapError(file_ + ":" + std::to_string(line_no_) + ": " + what);
  }
  bool NextLine(std::string& line) {
    if (!std::getline(in_, line)) return false;
    ++line_no_;
    return true;
  }

 private:
  std::istream& in_;
  std::string file_;
  std::istringstream line_stream_;
  int line_no_ = 0;
};

Channel ParseChannel(Tokenizer& tok, const std::string& name) {
  if (name == "Xposition") return Channel::kXpos;
  if (name == "Yposition") return Channel::kYpos;
  if (name == "Zposition") return Channel::kZpos;
  if (name == "Xrotation") return Channel::kXrot;
  if (name == "Yrotation") return Channel::kYrot;
  if (name == "Zrotation") return Channel::kZrot;
  tok.Fail("unknown channel '" + name + "'");
}

void ParseJoint(Tokenizer& tok, std::vector<BvhJoint>& joints, int parent, std::string name) {
  BvhJoint j;
  j.name = std::move(name);
  j.parent = parent;
  const int index = static_cast<int>(joints.size());
  joints.push_back(j);
  if (tok.Expect() != "{") tok.Fail("expected '{' after joint '" + joints[index].name + "'");
  while (true) {
    const std::string t = tok.Expect();
    if (t == "}") return;
    if (t == "OFFSET") {
      joints[index].offset = {tok.Number(), tok.Number(), tok.Number()};
    } else if (t == "CHANNELS") {
      const double n = tok.Number();
      if (n < 0 || n > 6 || n != std::floor(n)) tok.Fail("bad channel count");
      for (int c = 0; c < static_cast<int>(n); ++c) {
        joints[index].channels.push_back(ParseChannel(tok, tok.Expect()));
      }
    } else if (t == "JOINT") {
      ParseJoint(tok, joints, index, tok.Expect());
    } else if (t == "End") {
      tok.Expect();  // "Site"
      if (tok.Expect() != "{") tok.Fail("expected '{' after End Site");
      int depth = 1;
      while (depth > 0) {
        const std::string s = tok.Expect();
        if (s == "{") ++depth;
        if (s == "}") --depth;
      }
    } else {
      tok.Fail("unexpected '" + t + "' in joint '" + joints[index].name + "'");
    }
  }
}

}  // namespace

SourceMotion ReadBvh(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw MocapError("cannot open BVH file '" + path.string() + "'");
  Tokenizer tok(in, path.string());
  std::string t;
  if (!tok.Next(t) || t != "HIERARCHY") tok.Fail("not a BVH file (no HIERARCHY header)");
  std::vector<BvhJoint> joints;
  if (tok.Expect() != "ROOT") tok.Fail("expected ROOT");
  ParseJoint(tok, joints, -1, tok.Expect());
  if (tok.Expect() != "MOTION") tok.Fail("expected MOTION after the hierarchy");
  if (tok.Expect() != "Frames:") tok.Fail("expected 'Frames:'");
  const double n_frames = tok.Number();
  if (tok.Expect() != "Frame" || tok.Expect() != "Time:") tok.Fail("expected 'Frame Time:'");
  const double frame_time = tok.Number();
  if (!(frame_time > 0 && frame_time < 10)) tok.Fail("frame time must be positive");
  if (!(n_frames >= 1 && n_frames < 1e7)) tok.Fail("bad frame count");

  size_t n_channels = 0;
  for (const auto& j : joints) n_channels += j.channels.size();

  SourceMotion m;
  m.source = path.string();
  m.fps = 1.0 / frame_time;
  for (const auto& j : joints) {
    m.joints.push_back(j.name);
    m.parents.push_back(j.parent);
  }
  std::vector<double> values(n_channels);
  std::vector<Mat3> global(joints.size());
  std::string line;
  const double deg = std::numbers::pi / 180.0;
  while (static_cast<double>(m.frames.size()) < n_frames && tok.NextLine(line)) {
    std::istringstream ls(line);
    size_t k = 0;
    for (; k < n_channels && (ls >> values[k]); ++k) {
    }
    if (k == 0) continue;  // blank line
    if (k < n_channels) {
      tok.Fail("frame " + std::to_string(m.frames.size()) + " has " + std::to_string(k) +
               " values, expected " + std::to_string(n_channels));
    }
    std::vector<Vec3> pos(joints.size());
    size_t c = 0;
    for (size_t ji = 0; ji < joints.size(); ++ji) {
      const auto& j = joints[ji];
      Vec3 translation = j.offset;
      Mat3 r = Mat3::Identity();
      for (Channel ch : j.channels) {
        const double v = values[c++];
        switch (ch) {
          case Channel::kXpos:
            translation.x() = j.offset.x() + v;
            break;
          case Channel::kYpos:
            translation.y() = j.offset.y() + v;
            break;
          case Channel::kZpos:
            translation.z() = j.offset.z() + v;
            break;
          case Channel::kXrot:
            r = r * RotX(v * deg);
            break;
          case Channel::kYrot:
            r = r * RotY(v * deg);
            break;
          case Channel::kZrot:
            r = r * RotZ(v * deg);
            break;
        }
      }
      if (j.parent < 0) {
        global[ji] = r;
        pos[ji] = translation;
      } else {
        global[ji] = global[j.parent] * r;
        pos[ji] = pos[j.parent] + global[j.parent] * translation;
      }
    }
    m.frames.push_back(std::move(pos));
  }
  if (static_cast<double>(m.frames.size()) < n_frames) {
    tok.Fail("file ends after " + std::to_string(m.frames.size()) + " of " +
             std::to_string(static_cast<long>(n_frames)) + " frames (truncated?)");
  }
  return m;
}

}  // namespace flam::reward_service
