// Fitting primitive collision geometry (box, capsule, cylinder, sphere) to a triangle mesh, for the
// built-in H1 and H1-hand models: each primitive contains every vertex of the reference mesh, in
// the body frame, with the smallest volume over a few candidate orientations (the body axes and the
// mesh's principal axes).
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace flam::tools {

// Vertices of an STL file (binary or ASCII; a binary file may also start with "solid"), one row per
// triangle corner. Throws std::runtime_error naming the file when it is missing or malformed.
std::vector<Eigen::Vector3d> ReadStlVertices(const std::filesystem::path& path);

// Vertices of a Wavefront OBJ file (its "v x y z" lines). Throws std::runtime_error naming the file
// when it is missing, has a malformed vertex line or no vertices.
std::vector<Eigen::Vector3d> ReadObjVertices(const std::filesystem::path& path);

// Vertices of the mesh NAME: the first of <dir>/NAME.stl, <dir>/NAME.obj over `mesh_dirs` in order.
// Throws std::runtime_error listing where it looked when none exists.
std::vector<Eigen::Vector3d> ReadMeshVertices(const std::vector<std::filesystem::path>& mesh_dirs,
                                              const std::string& name);

enum class PrimitiveType { kBox, kCapsule, kCylinder, kSphere };

// Parses "box", "capsule", "cylinder", "sphere"; throws std::invalid_argument otherwise.
PrimitiveType ParsePrimitiveType(std::string_view name);

struct Primitive {
  PrimitiveType type = PrimitiveType::kBox;
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();        // body frame, m
  Eigen::Matrix3d frame = Eigen::Matrix3d::Identity();  // columns: geom axes in the body frame
  Eigen::Vector3d size =
      Eigen::Vector3d::Zero();  // MJCF size: box half-sizes; capsule/cylinder
                                // (radius, half-length, 0); sphere (radius, 0, 0)
  std::string orientation;      // "body" or "principal": which candidate won
  double Volume() const;
};

// The smallest primitive of `type` containing every vertex. The capsule/cylinder axis is the geom's
// z axis (MuJoCo's convention). Throws std::invalid_argument on an empty vertex list.
Primitive FitPrimitive(const std::vector<Eigen::Vector3d>& vertices, PrimitiveType type);

// True if `p` (expanded by `tol` m) contains point `x` (body frame).
bool Contains(const Primitive& p, const Eigen::Vector3d& x, double tol = 1e-9);

// The MJCF <geom> element for `p` (class "collision"), numbers rounded to 0.1 mm / 1e-6 in quats
// and rounded outward so the rounded geom still contains the mesh.
std::string ToMjcf(const Primitive& p, std::string_view geom_class = "collision");

// Rewrites the fitted geoms of an MJCF text: every run of <geom> lines right after a marker comment
//   <!-- fit mesh="NAME" type="T1 [T2 ...]" [split="AXIS C1 [C2 ...]"] [scale="S"] [class="C"] -->
// is replaced by the primitives fitted to mesh NAME (ReadMeshVertices over `mesh_dirs`), its
// vertices multiplied by S first (MJCF <mesh scale>, e.g. 0.001 for the Shadow hand's millimetre
// OBJs); with `split`, the mesh is cut at the given body-axis coordinates (after scaling) into
// slabs fitted one each, with one type per slab. The geoms get class C ("collision" by default).
// Writes one line per fitted primitive to `report`. Throws std::runtime_error on a malformed marker
// or a missing mesh.
std::string RefitModel(const std::string& model_text,
                       const std::vector<std::filesystem::path>& mesh_dirs, std::ostream& report);

}  // namespace flam::tools
