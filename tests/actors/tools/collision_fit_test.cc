// The primitive fitting behind the built-in H1's collision geometry: exact on primitives,
// containing on the reference meshes, and robust to both STL flavours.
#include "actors/tools/collision_fit.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/actors/test_support.h"

namespace flam::tools {
namespace {

namespace fs = std::filesystem;

std::vector<Eigen::Vector3d> BoxCorners(const Eigen::Vector3d& c, const Eigen::Vector3d& h,
                                        const Eigen::Matrix3d& rot) {
  std::vector<Eigen::Vector3d> v;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d s((i & 1) ? 1 : -1, (i & 2) ? 1 : -1, (i & 4) ? 1 : -1);
    v.push_back(c + rot * s.cwiseProduct(h));
  }
  return v;
}

TEST(CollisionFitTest, RecoversAnAxisAlignedBoxExactly) {
  const auto v = BoxCorners({0.1, -0.2, 0.3}, {0.05, 0.1, 0.2}, Eigen::Matrix3d::Identity());
  const Primitive p = FitPrimitive(v, PrimitiveType::kBox);
  EXPECT_TRUE(p.pos.isApprox(Eigen::Vector3d(0.1, -0.2, 0.3), 1e-12));
  EXPECT_TRUE(p.size.isApprox(Eigen::Vector3d(0.05, 0.1, 0.2), 1e-12));
  EXPECT_EQ(p.orientation, "body");
}

TEST(CollisionFitTest, FindsTheOrientationOfARotatedBox) {
  const Eigen::Matrix3d rot =
      Eigen::AngleAxisd(0.6, Eigen::Vector3d(1, 2, 3).normalized()).matrix();
  const auto v = BoxCorners({0, 0, 0}, {0.3, 0.1, 0.02}, rot);
  const Primitive p = FitPrimitive(v, PrimitiveType::kBox);
  EXPECT_EQ(p.orientation, "principal");
  EXPECT_NEAR(p.Volume(), 8 * 0.3 * 0.1 * 0.02, 1e-9);
}

TEST(CollisionFitTest, RecoversACapsuleFromPointsOnItsSurface) {
  // Capsule along z: radius 0.04, segment z in [-0.1, 0.1], centred at (0.01, 0.02, 0).
  std::vector<Eigen::Vector3d> v;
  for (int i = 0; i < 64; ++i) {
    const double a = 2 * M_PI * i / 64;
    for (double z : {-0.1, 0.0, 0.1})
      v.emplace_back(0.01 + 0.04 * std::cos(a), 0.02 + 0.04 * std::sin(a), z);
  }
  v.emplace_back(0.01, 0.02, 0.14);
  v.emplace_back(0.01, 0.02, -0.14);
  const Primitive p = FitPrimitive(v, PrimitiveType::kCapsule);
  EXPECT_NEAR(p.size.x(), 0.04, 1e-6);
  EXPECT_NEAR(p.size.y(), 0.1, 1e-6);
  EXPECT_NEAR(std::abs(p.frame.col(2).z()), 1.0, 1e-9);
  for (const auto& x : v) EXPECT_TRUE(Contains(p, x, 1e-9));
}

TEST(CollisionFitTest, ReadsBinaryStlsEvenWhenTheirHeaderSaysSolid) {
  const fs::path path = fs::temp_directory_path() / "flam_collision_fit_test.stl";
  {
    std::ofstream out(path, std::ios::binary);
    char header[80] = "solid looks like ascii";
    out.write(header, 80);
    const uint32_t n = 1;
    out.write(reinterpret_cast<const char*>(&n), 4);
    const float tri[12] = {0, 0, 1, 1, 2, 3, 4, 5, 6, 7, 8, 9};
    out.write(reinterpret_cast<const char*>(tri), sizeof(tri));
    const uint16_t attr = 0;
    out.write(reinterpret_cast<const char*>(&attr), 2);
  }
  const auto v = ReadStlVertices(path);
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v[2], Eigen::Vector3d(7, 8, 9));
  std::ofstream(path) << "solid s\nfacet normal 0 0 1\nouter loop\nvertex 1 2 3\nvertex 4 5 6\n"
                         "vertex 7 8 9.5\nendloop\nendfacet\nendsolid s\n";
  EXPECT_EQ(ReadStlVertices(path)[2], Eigen::Vector3d(7, 8, 9.5));
  std::ofstream(path) << "not an stl";
  EXPECT_THROW(ReadStlVertices(path), std::runtime_error);
  fs::remove(path);
  EXPECT_THROW(ReadStlVertices(path), std::runtime_error);
}

TEST(CollisionFitTest, RoundedGeomsStillContainEveryReferenceVertex) {
  const auto assets = sim::testing::HumanoidBenchAssets();
  if (!assets) GTEST_SKIP() << sim::testing::NoAssetsMessage();
  for (const char* mesh : {"left_knee_link", "torso_link", "right_ankle_link"}) {
    const auto v = ReadStlVertices(*assets / "h1" / "assets" / (std::string(mesh) + ".stl"));
    for (auto type : {PrimitiveType::kBox, PrimitiveType::kCapsule, PrimitiveType::kCylinder}) {
      const Primitive p = FitPrimitive(v, type);
      // Parse the rounded MJCF numbers back and check containment of the rounded geom.
      const std::string xml = ToMjcf(p);
      auto numbers = [&](const char* attr) {
        std::vector<double> out;
        const auto at = xml.find(std::string(attr) + "=\"");
        if (at == std::string::npos) return out;
        std::istringstream in(xml.substr(at + std::strlen(attr) + 2));
        for (double x; in >> x;) out.push_back(x);
        return out;
      };
      Primitive r = p;
      const auto size = numbers("size"), pos = numbers("pos"), quat = numbers("quat");
      for (size_t i = 0; i < size.size(); ++i) r.size[i] = size[i];
      r.pos = Eigen::Vector3d(pos[0], pos[1], pos[2]);
      if (quat.size() == 4) {
        r.frame = Eigen::Quaterniond(quat[0], quat[1], quat[2], quat[3]).normalized().matrix();
      }
      for (const auto& x : v) ASSERT_TRUE(Contains(r, x, 1e-9)) << mesh << " " << xml;
    }
  }
}

TEST(CollisionFitTest, FitsAScaledObjMeshFromTheSecondDirectoryIntoTheNamedClass) {
  const fs::path dir = fs::temp_directory_path() / "flam_collision_fit_obj";
  fs::create_directories(dir);
  {
    std::ofstream out(dir / "tip.obj");
    out << "# millimetres, as the Shadow hand's meshes\nvn 0 0 1\n";
    for (const auto& v : BoxCorners({0, 0, 20}, {5, 8, 10}, Eigen::Matrix3d::Identity())) {
      out << "v " << v.x() << " " << v.y() << " " << v.z() << "\n";
    }
    out << "f 1 2 3\n";
  }
  const std::string model =
      "  <!-- fit mesh=\"tip\" type=\"box\" scale=\"0.001\" class=\"hand\" -->\n"
      "  <geom/>\n";
  std::ostringstream report;
  const std::string out = RefitModel(model, {"/nonexistent", dir}, report);
  // Half-sizes 5, 8, 10 mm, grown by the 0.1 mm rounding slack of ToMjcf.
  EXPECT_NE(out.find("<geom class=\"hand\" type=\"box\" size=\"0.0051 0.0081 0.0101\" "
                     "pos=\"0 0 0.02\"/>"),
            std::string::npos)
      << out;
  fs::remove_all(dir);
}

TEST(CollisionFitTest, AMissingMeshNamesWhereItLooked) {
  std::ostringstream report;
  try {
    RefitModel("<!-- fit mesh=\"nothing\" type=\"box\" -->\n<geom/>\n", {"/tmp/a", "/tmp/b"},
               report);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/tmp/b/nothing.obj"), std::string::npos) << e.what();
  }
}

TEST(CollisionFitTest, RejectsBadMarkers) {
  std::ostringstream report;
  EXPECT_THROW(RefitModel("<mujoco/>", {"/tmp"}, report), std::runtime_error);  // no marker
  EXPECT_THROW(RefitModel("<!-- fit mesh=\"x\" type=\"box\" -->\n</body>\n", {"/tmp"}, report),
               std::runtime_error);  // no geom after it
  EXPECT_THROW(RefitModel("<!-- fit mesh=\"x\" type=\"box\" colour=\"red\" -->\n<geom/>\n",
                          {"/tmp"}, report),
               std::runtime_error);  // unknown attribute
  EXPECT_THROW(ParsePrimitiveType("cone"), std::invalid_argument);
}

}  // namespace
}  // namespace flam::tools
