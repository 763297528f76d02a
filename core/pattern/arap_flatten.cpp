#include "core/pattern/arap_flatten.h"

#include "core/pattern/arap_solve.h"
#include "core/util/error.h"

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Error_code.h>
#include <CGAL/Surface_mesh_parameterization/LSCM_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>

#include <cmath>
#include <vector>

namespace stylevo {

Eigen::MatrixX2d lscmFlatten(const Eigen::MatrixX3d& positions, const Eigen::MatrixX3i& faces,
                             const std::string& name) {
  using Kernel = CGAL::Simple_cartesian<double>;
  using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
  using VD = Mesh::Vertex_index;
  using HD = Mesh::Halfedge_index;
  namespace SMP = CGAL::Surface_mesh_parameterization;

  Mesh mesh;
  std::vector<VD> vertex;
  vertex.reserve(positions.rows());
  for (int i = 0; i < positions.rows(); ++i)
    vertex.push_back(mesh.add_vertex(Kernel::Point_3(positions(i, 0), positions(i, 1), positions(i, 2))));
  for (int f = 0; f < faces.rows(); ++f)
    if (mesh.add_face(vertex[faces(f, 0)], vertex[faces(f, 1)], vertex[faces(f, 2)]) == Mesh::null_face())
      throw Error(name + ": face " + std::to_string(f) + " cannot be added to the parameterisation mesh");
  const HD border = CGAL::Polygon_mesh_processing::longest_border(mesh).first;
  if (border == Mesh::null_halfedge()) throw Error(name + ": no boundary to flatten");
  auto uv = mesh.add_property_map<VD, Kernel::Point_2>("v:uv").first;
  // LSCM with two pinned boundary vertices far apart (CGAL's Two_vertices_parameterizer_3): free boundary.
  const SMP::Error_code status = SMP::parameterize(mesh, SMP::LSCM_parameterizer_3<Mesh>(), border, uv);
  if (status != SMP::OK) throw Error(name + ": LSCM parameterisation failed (" + SMP::get_error_message(status) + ")");
  Eigen::MatrixX2d out(positions.rows(), 2);
  for (int i = 0; i < positions.rows(); ++i) out.row(i) << uv[vertex[i]].x(), uv[vertex[i]].y();
  // LSCM's scale is arbitrary: scale to the 3D area; keep the faces' orientation (a mirrored map has negative total
  // signed area).
  double area2 = 0.0, area3 = 0.0;
  for (int f = 0; f < faces.rows(); ++f) {
    const Eigen::Vector2d a = out.row(faces(f, 0)), b = out.row(faces(f, 1)), c = out.row(faces(f, 2));
    const Eigen::Vector2d u = b - a, v = c - a;
    area2 += 0.5 * (u.x() * v.y() - u.y() * v.x());
    const Eigen::Vector3d p = positions.row(faces(f, 0)), q = positions.row(faces(f, 1)),
                          r = positions.row(faces(f, 2));
    area3 += 0.5 * (q - p).cross(r - p).norm();
  }
  if (!(std::abs(area2) > 0.0) || !out.allFinite()) throw Error(name + ": LSCM parameterisation is degenerate");
  out *= std::sqrt(area3 / std::abs(area2));
  if (area2 < 0.0) out.col(0) = -out.col(0);
  return out;
}

Eigen::MatrixX2d arapFlatten(const Eigen::MatrixX3d& positions, const Eigen::MatrixX3i& faces, const std::string& name,
                             const ArapOptions& options, ArapReport* report) {
  Eigen::MatrixX2d uv = lscmFlatten(positions, faces, name);
  if (report) report->lscmFlipped = countFlipped(faces, uv);
  std::vector<bool> fixed(positions.rows(), false);
  fixed[0] = true; // free boundary: one pinned vertex fixes the translation (rotation is free, as is the energy)
  const ArapSolveResult r = arapSolve(positions, faces, fixed, uv, name, {options.iterations, options.tolerance});
  if (report) {
    report->energy = r.energy;
    report->iterations = r.iterations;
  }
  return uv;
}

} // namespace stylevo
