#include "actors/tools/collision_fit.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <numbers>
#include <random>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace flam::tools {
namespace {

constexpr double kPi = std::numbers::pi;

std::vector<Eigen::Vector3d> ParseAsciiStl(const std::string& text, const std::string& name) {
  std::vector<Eigen::Vector3d> out;
  std::istringstream in(text);
  std::string word;
  while (in >> word) {
    if (word != "vertex") continue;
    Eigen::Vector3d v;
    if (!(in >> v.x() >> v.y() >> v.z())) {
      throw std::runtime_error("STL " + name + ": malformed 'vertex' line");
    }
    out.push_back(v);
  }
  if (out.empty() || out.size() % 3 != 0) {
    throw std::runtime_error("STL " + name + ": no triangles found (neither binary nor ASCII STL)");
  }
  return out;
}

// Smallest circle containing 2D points (randomised incremental algorithm, Welzl 1991; expected
// linear time). Returns centre and radius.
std::pair<Eigen::Vector2d, double> MinEnclosingCircle(std::vector<Eigen::Vector2d> p) {
  std::mt19937 rng(12345);  // fixed: the fit must be reproducible
  std::shuffle(p.begin(), p.end(), rng);
  auto circle2 = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return std::make_pair(Eigen::Vector2d((a + b) / 2), (a - b).norm() / 2);
  };
  auto circle3 = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
    const Eigen::Vector2d ab = b - a, ac = c - a;
    const double d = 2 * (ab.x() * ac.y() - ab.y() * ac.x());
    if (std::abs(d) < 1e-18) {  // collinear: the widest pair
      auto c1 = circle2(a, b), c2 = circle2(a, c), c3 = circle2(b, c);
      if (c1.second >= c2.second && c1.second >= c3.second) return c1;
      return c2.second >= c3.second ? c2 : c3;
    }
    const double ux = (ac.y() * ab.squaredNorm() - ab.y() * ac.squaredNorm()) / d;
    const double uy = (ab.x() * ac.squaredNorm() - ac.x() * ab.squaredNorm()) / d;
    const Eigen::Vector2d centre = a + Eigen::Vector2d(ux, uy);
    return std::make_pair(centre, (centre - a).norm());
  };
  const double eps = 1e-12;
  auto inside = [&](const std::pair<Eigen::Vector2d, double>& c, const Eigen::Vector2d& q) {
    return (q - c.first).norm() <= c.second + eps;
  };
  std::pair<Eigen::Vector2d, double> c(p[0], 0.0);
  for (size_t i = 1; i < p.size(); ++i) {
    if (inside(c, p[i])) continue;
    c = {p[i], 0.0};
    for (size_t j = 0; j < i; ++j) {
      if (inside(c, p[j])) continue;
      c = circle2(p[i], p[j]);
      for (size_t k = 0; k < j; ++k) {
        if (!inside(c, p[k])) c = circle3(p[i], p[j], p[k]);
      }
    }
  }
  return c;
}

// Right-handed principal axes of the vertex cloud, largest variance first.
Eigen::Matrix3d PrincipalAxes(const std::vector<Eigen::Vector3d>& v) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& x : v) mean += x;
  mean /= static_cast<double>(v.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& x : v) cov += (x - mean) * (x - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  Eigen::Matrix3d axes;
  for (int i = 0; i < 3; ++i) axes.col(i) = es.eigenvectors().col(2 - i);
  // Sign convention: each axis points along the body axis it is closest to, positively.
  for (int i = 0; i < 3; ++i) {
    Eigen::Index k;
    axes.col(i).cwiseAbs().maxCoeff(&k);
    if (axes(k, i) < 0) axes.col(i) = -axes.col(i);
  }
  if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
  return axes;
}

Primitive FitBox(const std::vector<Eigen::Vector3d>& v, const Eigen::Matrix3d& frame) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  for (const auto& x : v) {
    const Eigen::Vector3d y = frame.transpose() * x;
    lo = lo.cwiseMin(y);
    hi = hi.cwiseMax(y);
  }
  Primitive p;
  p.type = PrimitiveType::kBox;
  p.frame = frame;
  p.pos = frame * ((lo + hi) / 2);
  p.size = (hi - lo) / 2;
  return p;
}

// Capsule or cylinder around axis `frame.col(2)`.
Primitive FitRound(const std::vector<Eigen::Vector3d>& v, const Eigen::Matrix3d& frame,
                   PrimitiveType type) {
  std::vector<Eigen::Vector2d> radial(v.size());
  std::vector<double> t(v.size());
  for (size_t i = 0; i < v.size(); ++i) {
    const Eigen::Vector3d y = frame.transpose() * v[i];
    radial[i] = y.head<2>();
    t[i] = y.z();
  }
  const auto [centre, r0] = MinEnclosingCircle(radial);
  std::vector<double> r(v.size());
  for (size_t i = 0; i < v.size(); ++i) r[i] = (radial[i] - centre).norm();
  Primitive best;
  best.type = type;
  best.frame = frame;
  double best_volume = INFINITY;
  if (type == PrimitiveType::kCylinder) {
    const auto [tmin, tmax] = std::minmax_element(t.begin(), t.end());
    best.size = {r0, (*tmax - *tmin) / 2, 0};
    best.pos = frame * Eigen::Vector3d(centre.x(), centre.y(), (*tmax + *tmin) / 2);
    return best;
  }
  // Capsule: for radius R, the segment [a, b] must bring every vertex within R of it:
  // a = min_i t_i + sqrt(R^2 - r_i^2), b = max_i t_i - sqrt(R^2 - r_i^2). A larger R can shorten
  // the segment enough to lower the volume, so scan R.
  for (int k = 0; k <= 200; ++k) {
    const double radius = r0 * (1 + k * 0.01);
    double a = INFINITY, b = -INFINITY;
    for (size_t i = 0; i < v.size(); ++i) {
      const double s = std::sqrt(std::max(0.0, radius * radius - r[i] * r[i]));
      a = std::min(a, t[i] + s);
      b = std::max(b, t[i] - s);
    }
    if (a >
        b) {  // a sphere of radius radius around the mid point covers it; shrink the segment to it
      const double mid = (a + b) / 2;
      a = b = mid;
    }
    const double half = (b - a) / 2;
    const double volume =
        kPi * radius * radius * 2 * half + 4.0 / 3.0 * kPi * radius * radius * radius;
    if (volume < best_volume) {
      best_volume = volume;
      best.size = {radius, half, 0};
      best.pos = frame * Eigen::Vector3d(centre.x(), centre.y(), (a + b) / 2);
    }
  }
  return best;
}

// Frames whose z axis is each column of `axes` in turn (right-handed).
std::vector<Eigen::Matrix3d> AxisFrames(const Eigen::Matrix3d& axes) {
  std::vector<Eigen::Matrix3d> out;
  for (int k = 0; k < 3; ++k) {
    Eigen::Matrix3d f;
    f.col(0) = axes.col((k + 1) % 3);
    f.col(1) = axes.col((k + 2) % 3);
    f.col(2) = axes.col(k);
    out.push_back(f);
  }
  return out;
}

std::string Num(double x) {
  std::ostringstream os;
  os.precision(10);
  if (std::abs(x) < 5e-11) x = 0;
  os << x;
  return os.str();
}

// Splits `v` into slabs along body axis `axis` at the increasing `cuts`.
std::vector<std::vector<Eigen::Vector3d>> Slabs(const std::vector<Eigen::Vector3d>& v, int axis,
                                                const std::vector<double>& cuts) {
  std::vector<std::vector<Eigen::Vector3d>> out(cuts.size() + 1);
  for (const auto& x : v) {
    size_t k = 0;
    while (k < cuts.size() && x[axis] >= cuts[k]) ++k;
    out[k].push_back(x);
  }
  return out;
}

std::vector<std::string> Words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

}  // namespace

std::vector<Eigen::Vector3d> ReadStlVertices(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open STL file " + path.string());
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string name = path.string();
  if (bytes.size() >= 84) {
    uint32_t count = 0;
    std::memcpy(&count, bytes.data() + 80, 4);
    if (bytes.size() == 84 + 50ull * count && count > 0) {
      std::vector<Eigen::Vector3d> out;
      out.reserve(3ull * count);
      for (uint32_t i = 0; i < count; ++i) {
        const char* tri = bytes.data() + 84 + 50ull * i + 12;  // skip the normal
        for (int c = 0; c < 3; ++c) {
          float xyz[3];
          std::memcpy(xyz, tri + 12 * c, 12);
          out.emplace_back(xyz[0], xyz[1], xyz[2]);
        }
      }
      return out;
    }
  }
  if (bytes.rfind("solid", 0) == 0) return ParseAsciiStl(bytes, name);
  throw std::runtime_error("STL " + name + ": size " + std::to_string(bytes.size()) +
                           " matches neither a binary STL nor an ASCII one");
}

PrimitiveType ParsePrimitiveType(std::string_view name) {
  if (name == "box") return PrimitiveType::kBox;
  if (name == "capsule") return PrimitiveType::kCapsule;
  if (name == "cylinder") return PrimitiveType::kCylinder;
  if (name == "sphere") return PrimitiveType::kSphere;
  throw std::invalid_argument("unknown primitive type '" + std::string(name) +
                              "'; allowed are box, capsule, cylinder, sphere");
}

double Primitive::Volume() const {
  switch (type) {
    case PrimitiveType::kBox:
      return 8 * size.x() * size.y() * size.z();
    case PrimitiveType::kCapsule:
      return kPi * size.x() * size.x() * 2 * size.y() + 4.0 / 3.0 * kPi * std::pow(size.x(), 3);
    case PrimitiveType::kCylinder:
      return kPi * size.x() * size.x() * 2 * size.y();
    case PrimitiveType::kSphere:
      return 4.0 / 3.0 * kPi * std::pow(size.x(), 3);
  }
  return 0;
}

Primitive FitPrimitive(const std::vector<Eigen::Vector3d>& vertices, PrimitiveType type) {
  if (vertices.empty()) throw std::invalid_argument("FitPrimitive: no vertices");
  const Eigen::Matrix3d body = Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d principal = PrincipalAxes(vertices);
  if (type == PrimitiveType::kSphere) {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
    for (const auto& x : vertices) {
      lo = lo.cwiseMin(x);
      hi = hi.cwiseMax(x);
    }
    Primitive p;
    p.type = type;
    p.pos = (lo + hi) / 2;
    double r = 0;
    for (const auto& x : vertices) r = std::max(r, (x - p.pos).norm());
    p.size = {r, 0, 0};
    p.orientation = "body";
    return p;
  }
  Primitive best;
  double best_volume = INFINITY;
  for (const auto& [axes, label] : {std::pair{body, "body"}, std::pair{principal, "principal"}}) {
    std::vector<Primitive> candidates;
    if (type == PrimitiveType::kBox) {
      candidates.push_back(FitBox(vertices, axes));
    } else {
      for (const auto& f : AxisFrames(axes)) candidates.push_back(FitRound(vertices, f, type));
    }
    for (auto& c : candidates) {
      // Prefer the body frame unless the principal frame is clearly (>2%) smaller: axis-aligned
      // geometry is easier to read and check.
      const double volume = c.Volume() * (std::string_view(label) == "body" ? 0.98 : 1.0);
      if (volume < best_volume) {
        best_volume = volume;
        best = c;
        best.orientation = label;
      }
    }
  }
  return best;
}

bool Contains(const Primitive& p, const Eigen::Vector3d& x, double tol) {
  const Eigen::Vector3d y = p.frame.transpose() * (x - p.pos);
  switch (p.type) {
    case PrimitiveType::kBox:
      return (y.cwiseAbs() - p.size).maxCoeff() <= tol;
    case PrimitiveType::kCapsule: {
      const double z = std::clamp(y.z(), -p.size.y(), p.size.y());
      return (y - Eigen::Vector3d(0, 0, z)).norm() <= p.size.x() + tol;
    }
    case PrimitiveType::kCylinder:
      return y.head<2>().norm() <= p.size.x() + tol && std::abs(y.z()) <= p.size.y() + tol;
    case PrimitiveType::kSphere:
      return y.norm() <= p.size.x() + tol;
  }
  return false;
}

std::string ToMjcf(const Primitive& p, std::string_view geom_class) {
  // Rounded outward: positions to 0.1 mm, then sizes grown by 0.1 mm (covers the position rounding
  // and the quaternion rounding over links < 1 m) and rounded up to 0.1 mm.
  auto round4 = [](double x) { return std::round(x * 1e4) / 1e4; };
  auto up4 = [](double x) { return std::ceil(x * 1e4 - 1e-9) / 1e4; };
  std::string type;
  int nsize = 3;
  switch (p.type) {
    case PrimitiveType::kBox:
      type = "box";
      break;
    case PrimitiveType::kCapsule:
      type = "capsule", nsize = 2;
      break;
    case PrimitiveType::kCylinder:
      type = "cylinder", nsize = 2;
      break;
    case PrimitiveType::kSphere:
      type = "sphere", nsize = 1;
      break;
  }
  std::string size;
  for (int i = 0; i < nsize; ++i) {
    // A capsule's half-length is not an outer dimension; only the radius gets the slack.
    const bool grow = !(p.type == PrimitiveType::kCapsule && i == 1);
    if (i) size += ' ';
    size += Num(grow ? up4(p.size[i] + 1e-4) : up4(p.size[i]));
  }
  std::string out = "<geom class=\"" + std::string(geom_class) + "\" type=\"" + type +
                    "\" size=\"" + size + "\" pos=\"" + Num(round4(p.pos.x())) + " " +
                    Num(round4(p.pos.y())) + " " + Num(round4(p.pos.z())) + "\"";
  if (!p.frame.isIdentity(1e-9) && p.type != PrimitiveType::kSphere) {
    Eigen::Quaterniond q(p.frame);
    q.normalize();
    if (q.w() < 0) q.coeffs() = -q.coeffs();
    auto round6 = [](double x) { return std::round(x * 1e6) / 1e6; };
    out += " quat=\"" + Num(round6(q.w())) + " " + Num(round6(q.x())) + " " + Num(round6(q.y())) +
           " " + Num(round6(q.z())) + "\"";
  }
  return out + "/>";
}

std::vector<Eigen::Vector3d> ReadObjVertices(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open OBJ file " + path.string());
  std::vector<Eigen::Vector3d> out;
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    if (line.rfind("v ", 0) != 0) continue;  // vn, vt, f, comments...
    std::istringstream fields(line.substr(2));
    Eigen::Vector3d v;
    if (!(fields >> v.x() >> v.y() >> v.z())) {
      throw std::runtime_error("OBJ " + path.string() + " line " + std::to_string(line_no) +
                               ": malformed vertex");
    }
    out.push_back(v);
  }
  if (out.empty()) throw std::runtime_error("OBJ " + path.string() + ": no vertices");
  return out;
}

std::vector<Eigen::Vector3d> ReadMeshVertices(const std::vector<std::filesystem::path>& mesh_dirs,
                                              const std::string& name) {
  std::string tried;
  for (const auto& dir : mesh_dirs) {
    for (const char* ext : {".stl", ".obj"}) {
      const auto path = dir / (name + ext);
      if (std::filesystem::is_regular_file(path)) {
        return std::string_view(ext) == ".stl" ? ReadStlVertices(path) : ReadObjVertices(path);
      }
      tried += (tried.empty() ? "" : ", ") + path.string();
    }
  }
  throw std::runtime_error("mesh '" + name + "' not found (looked for " + tried + ")");
}

std::string RefitModel(const std::string& model_text,
                       const std::vector<std::filesystem::path>& mesh_dirs, std::ostream& report) {
  static const std::regex marker(R"re(<!--\s*fit\s+(.*?)\s*-->)re");
  static const std::regex attribute(R"re(\s*([a-z]+)="([^"]*)")re");
  std::istringstream in(model_text);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  std::vector<std::string> out;
  int fitted = 0;
  for (size_t i = 0; i < lines.size(); ++i) {
    out.push_back(lines[i]);
    std::smatch m;
    if (!std::regex_search(lines[i], m, marker)) continue;
    const std::string where = "line " + std::to_string(i + 1) + ": ";
    std::map<std::string, std::string> attrs;
    std::string rest = m[1].str();
    for (std::smatch a; std::regex_search(rest, a, attribute) && a.position(0) == 0;) {
      attrs[a[1].str()] = a[2].str();
      rest = a.suffix().str();
    }
    if (rest.find_first_not_of(" \t") != std::string::npos) {
      throw std::runtime_error(
          std::string(where).append("cannot read the fit marker at '").append(rest).append("'"));
    }
    for (const auto& [key, value] : attrs) {
      if (key != "mesh" && key != "type" && key != "split" && key != "scale" && key != "class") {
        throw std::runtime_error(std::string(where)
                                     .append("unknown fit marker attribute '")
                                     .append(key)
                                     .append("' (allowed: mesh, type, split, scale, class)"));
      }
    }
    if (!attrs.count("mesh") || !attrs.count("type")) {
      throw std::runtime_error(where + "a fit marker needs mesh=\"...\" and type=\"...\"");
    }
    // The geoms a marker owns: every <geom .../> line right after it.
    size_t end = i + 1;
    while (end < lines.size() && lines[end].find_first_not_of(' ') != std::string::npos &&
           lines[end].compare(lines[end].find_first_not_of(' '), 5, "<geom") == 0) {
      ++end;
    }
    if (end == i + 1)
      throw std::runtime_error(where + "a fit marker must be followed by <geom> lines");
    const std::string indent = lines[i + 1].substr(0, lines[i + 1].find('<'));
    const std::string& mesh = attrs["mesh"];
    auto vertices = ReadMeshVertices(mesh_dirs, mesh);
    if (attrs.count("scale")) {
      double scale = 0;
      try {
        scale = std::stod(attrs["scale"]);
      } catch (const std::exception&) {
        scale = 0;
      }
      if (!(scale > 0)) throw std::runtime_error(where + "scale must be a positive number");
      for (auto& v : vertices) v *= scale;
    }
    std::vector<double> cuts;
    int axis = 0;
    if (attrs.count("split")) {
      const auto words = Words(attrs["split"]);
      if (words.size() < 2 || words[0].size() != 1 || words[0][0] < 'x' || words[0][0] > 'z') {
        throw std::runtime_error(where + "split is \"AXIS C1 [C2 ...]\" with AXIS x, y or z");
      }
      axis = words[0][0] - 'x';
      for (size_t k = 1; k < words.size(); ++k) cuts.push_back(std::stod(words[k]));
      if (!std::is_sorted(cuts.begin(), cuts.end())) {
        throw std::runtime_error(where + "split positions must increase");
      }
    }
    const auto parts = Slabs(vertices, axis, cuts);
    const auto types = Words(attrs["type"]);
    if (types.size() != parts.size()) {
      throw std::runtime_error(where + "give one type per part (" + std::to_string(parts.size()) +
                               " parts)");
    }
    const std::string geom_class = attrs.count("class") ? attrs["class"] : "collision";
    for (size_t k = 0; k < parts.size(); ++k) {
      if (parts[k].empty())
        throw std::runtime_error(where + "part " + std::to_string(k) + " is empty");
      const auto prim = FitPrimitive(parts[k], ParsePrimitiveType(types[k]));
      out.push_back(indent + ToMjcf(prim, geom_class));
      report << mesh << " part " << k << ": " << types[k] << " (" << prim.orientation
             << " axes), volume " << prim.Volume() * 1e3 << " L, " << parts[k].size()
             << " vertices\n";
    }
    i = end - 1;
    ++fitted;
  }
  if (fitted == 0) throw std::runtime_error("no fit markers found in the model");
  std::string text;
  for (const auto& line : out) text += line + "\n";
  return text;
}

}  // namespace flam::tools
