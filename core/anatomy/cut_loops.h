#pragma once
// Internal to core/anatomy: inserting a cut loop into a triangle mesh. The plane's section loop around an anchor
// becomes an edge loop: vertices within snapTol of the plane are put on it (moved onto it when `move`, else only
// treated as on it), edges crossing it are split and their faces re-triangulated. Other sections of the same
// plane (another limb) are left alone.
#include <Eigen/Dense>
#include <array>
#include <string>
#include <vector>

namespace stylevo::anatomy_detail {

struct CutMesh {
  std::vector<Eigen::Vector3d> positions;
  std::vector<std::array<int, 3>> faces;
  std::vector<int> faceParent;       // face of the original mesh each face lies in
  std::vector<int> vertexOrigin;     // original vertex, or -1 for a vertex made by splitting an edge
  std::vector<int> vertexParentFace; // for split vertices: an original face containing it (-1 otherwise)

  static CutMesh fromArrays(const Eigen::MatrixX3d& P, const Eigen::MatrixX3i& F);
  Eigen::MatrixX3d positionMatrix() const;
  Eigen::MatrixX3i faceMatrix() const;
};

// Returns the loop's vertices in order. Throws Error naming `name` when the plane has no section around the
// anchor, the section is open, or the resulting loop is not simple.
std::vector<int> insertCutLoop(CutMesh& m, const Eigen::Vector4d& plane, const Eigen::Vector3d& anchor, double snapTol,
                               bool move, const std::string& name);

} // namespace stylevo::anatomy_detail
