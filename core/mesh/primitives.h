#pragma once
// Analytic test surfaces (centimetres): spheres, open cylinders and flat grids. Used by tests, benchmarks and
// the CLI's self-checks, where exact geodesic distances are known.
#include "core/mesh/body.h"

namespace stylevo {

// Icosphere of the given radius, subdivided until its mean edge length is at most targetEdge.
// Vertex count is 10 * 4^s + 2 for s subdivisions.
Body makeSphere(double radius, double targetEdge);
Body makeIcosphere(double radius, int subdivisions);

// Open cylinder around the Y axis from y = 0 to y = height, two boundary loops, edges close to targetEdge.
Body makeCylinder(double radius, double height, double targetEdge);

// Flat grid in the XZ plane (normal +Y), nx by nz cells of size cell, corner at the origin; one boundary loop.
Body makeGrid(int nx, int nz, double cell);

} // namespace stylevo
