#pragma once
// Streamline tracing for display (paper §3.2, Fig. 3 right): evenly spread seeds, integration of the per-face
// constant field inside faces and across edges, following the branch of the N-direction field that best
// continues the current direction; a line stops at the boundary, where the field is undecided (small |z|),
// at its maximum length, or when it comes too close to another line (or to itself).
#include "core/mesh/body.h"
#include "core/mesh/face_segment.h"
#include "core/streamlines/direction_field.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace stylevo {

struct TraceOptions {
  double separation = 3.0;     // cm: seeds are at least this far from each other and from traced lines
  double stopRatio = 0.5;      // a line stops when closer than stopRatio * separation to another line
  double maxLength = 150.0;    // cm: maximum length of each half (forward, backward) of a line
  double minLength = 3.0;      // cm: shorter lines are dropped
  double minConfidence = 0.02; // stop where the field magnitude |z_f| (DirectionField::magnitudes) is below
  std::uint64_t seed = 1;      // seeds the candidate sampler (results are a function of this and the field)
};

// Chooses the direction to follow in `face`, given the direction the curve arrives with (unit, in 3D). Return a
// zero vector to stop.
using DirectionChooser = std::function<Eigen::Vector3d(int face, const Eigen::Vector3d& previous)>;
// Called with every new curve point (position, arc length so far); return true to stop there.
using StopTest = std::function<bool(const Eigen::Vector3d& position, double arcLength)>;

struct CurveTrace {
  SurfacePolyline segments;
  double length = 0.0;
  enum class Stop { Boundary, Chooser, Stuck, MaxLength, StopTest } stop = Stop::MaxLength;
};

// Integrates a curve from `start` with initial direction `direction` (projected into the start face): straight
// inside each face along chooser(face, previous), across the exit edge into the neighbour, until a stop.
CurveTrace traceCurve(const Body& body, const SurfacePoint& start, const Eigen::Vector3d& direction,
                      const DirectionChooser& chooser, double maxLength, const StopTest& stop = {});

// The branch of the N-direction field in face f closest to `previous` (unit).
Eigen::Vector3d fieldBranch(const Body& body, const DirectionField& field, int f, const Eigen::Vector3d& previous);

// Evenly spaced streamlines of the field over the whole surface.
std::vector<SurfacePolyline> traceStreamlines(const Body& body, const DirectionField& field,
                                              const TraceOptions& options = {});

} // namespace stylevo
