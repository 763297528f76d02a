#include "core/pattern/arap_flatten.h"

#include "core/util/error.h"

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/ARAP_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Error_code.h>
#include <CGAL/Surface_mesh_parameterization/LSCM_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>

#include <memory>
#include <vector>

namespace stylevo {
namespace {

// CGAL's default ARAP solver traits (Eigen SparseLU) factorise the global step's matrix on every call, although it
// is the same matrix in every iteration (ARAP_parameterizer_3 builds it once): factorise on the first call only.
using SparseLuTraits = CGAL::Eigen_solver_traits<
    Eigen::SparseLU<CGAL::Eigen_sparse_matrix<double>::EigenType, Eigen::COLAMDOrdering<int>>>;

class FactorOnceTraits : public SparseLuTraits {
public:
  bool linear_solver(const Matrix& A, const Vector& B, Vector& X, NT& D) {
    D = 1;
    const auto& M = A.eigen_object();
    const double checksum = M.coeffs().sum();
    if (!state_->factored || state_->rows != M.rows() || state_->nonZeros != M.nonZeros() ||
        state_->checksum != checksum) {
      solver().compute(M);
      if (solver().info() != Eigen::Success) return false;
      *state_ = State{true, M.rows(), M.nonZeros(), checksum};
    }
    X = solver().solve(B);
    return solver().info() == Eigen::Success;
  }

private:
  struct State {
    bool factored = false;
    Eigen::Index rows = 0, nonZeros = 0;
    double checksum = 0.0;
  };
  std::shared_ptr<State> state_ = std::make_shared<State>(); // shared by copies, like the solver itself
};

} // namespace

Eigen::MatrixX2d arapFlatten(const Eigen::MatrixX3d& positions, const Eigen::MatrixX3i& faces, const std::string& name,
                             const ArapOptions& options, bool* usedLscm) {
  if (usedLscm) *usedLscm = false;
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
  using Parameterizer = SMP::ARAP_parameterizer_3<Mesh, CGAL::Default, FactorOnceTraits>;
  Parameterizer parameterizer(Parameterizer::Border_parameterizer(), FactorOnceTraits(), 1000.0,
                              static_cast<unsigned>(options.iterations), options.tolerance);
  SMP::Error_code status = SMP::parameterize(mesh, parameterizer, border, uv);
  if (status != SMP::OK && usedLscm) {
    // ARAP's global step can be singular (free boundary, negative cotan weights on slivers): LSCM alone, which
    // pins two vertices, is the fallback.
    *usedLscm = true;
    status = SMP::parameterize(mesh, SMP::LSCM_parameterizer_3<Mesh>(), border, uv);
  }
  if (status != SMP::OK) throw Error(name + ": ARAP parameterisation failed (" + SMP::get_error_message(status) + ")");

  Eigen::MatrixX2d out(positions.rows(), 2);
  for (int i = 0; i < positions.rows(); ++i) out.row(i) << uv[vertex[i]].x(), uv[vertex[i]].y();
  // Keep the faces' orientation (a mirrored map has negative total signed area).
  double signedArea = 0.0;
  for (int f = 0; f < faces.rows(); ++f) {
    const Eigen::Vector2d a = out.row(faces(f, 0)), b = out.row(faces(f, 1)), c = out.row(faces(f, 2));
    const Eigen::Vector2d u = b - a, v = c - a;
    signedArea += u.x() * v.y() - u.y() * v.x();
  }
  if (signedArea < 0.0) out.col(0) = -out.col(0);
  return out;
}

} // namespace stylevo
