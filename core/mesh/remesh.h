#pragma once
// Isotropic remeshing to a target edge length (Botsch & Kobbelt, "A remeshing approach to multiresolution
// modeling", SGP 2004). Each iteration: split edges longer than 4/3 L at their midpoint; collapse edges shorter
// than 4/5 L unless that creates an edge longer than 4/3 L or flips a face; flip edges that bring the valences
// closer to 6 (4 on the boundary); tangential relaxation (area-weighted centroid, moved in the tangent plane);
// projection to the closest point of the input surface.
//
// Boundaries are kept: boundary edges are split but never flipped, a boundary vertex only collapses along the
// boundary into its boundary neighbour, and boundary vertices relax along the boundary and are projected back onto
// the input's boundary polyline. So closed meshes stay closed and the number of boundary loops is unchanged.
#include "core/mesh/body.h"

namespace stylevo {

struct RemeshOptions {
  double targetEdge = 1.0;    // cm
  int iterations = 5;         // split/collapse/flip/relax/project rounds
  bool projectToInput = true; // project vertices back onto the input surface after each relaxation
  int relaxationSteps = 1;    // tangential smoothing passes per iteration
  // Fraction of the tangential smoothing step taken (1 = Botsch & Kobbelt's full step). Less keeps tight folds
  // (armpits, ears, fingers) better: on the real body at 1 cm, 0.5 cuts the drift there (max deviation 0.6 cm
  // instead of 0.95) for a smallest angle of 15 instead of 23 degrees.
  double relaxation = 0.5;
};

struct RemeshStats {
  int splits = 0;
  int collapses = 0;
  int flips = 0;
};

// Returns a new Body (named like the input). Throws Error when targetEdge is not positive or so small that the
// result would have more than 2e7 faces.
Body remesh(const Body& body, const RemeshOptions& options = {}, RemeshStats* stats = nullptr);

} // namespace stylevo
