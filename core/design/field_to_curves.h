#pragma once
// Field -> curves (paper §3.3, Fig. 6; ALGORITHMS.md "Field -> curves"): band mesh cut at the exact zero
// contour, decimated to its boundary vertices, chordal axis with pruning and X-junction merging (band_mesh.h),
// then: terminals close to the domain boundary are extended onto it (a seam running into a cuff; a curve whose axis
// ran on along the boundary over a filled panel, cut out by chordalAxis, along its direction), the axis is
// smoothed (junctions, terminals and boundary ends fixed), every point is projected to the closest body face
// (FaceBvh), consecutive points are joined by surface paths, the junction graph is rebuilt, and free fragments
// (no junction, shorter than minFragmentLength) are dropped as noise.
#include "core/design/band_caps.h"
#include "core/design/band_mesh.h"
#include "core/design/curve_network.h"
#include "core/design/design_field.h"

#include <array>
#include <memory>

namespace stylevo {

class FaceBvh;
class SurfacePathTracer;

struct FieldToCurvesOptions {
  ChordalAxisOptions axis;             // pruning (minSleeve = 3) and X merging (1 cm ~ deltaD)
  double maxNormalDeviationDeg = 90.0; // decimater's normal-flip guard
  double boundarySnapDistance = 2.0;   // cm: a terminal this close to the domain boundary is extended onto it
  // cm: a curve whose axis ran on along the domain boundary over a filled panel (ChordalAxisOptions::minOpenLength)
  // ends at the chord before that run and is extended along its direction onto the boundary, up to this far and
  // through the band; failing that, to the nearest boundary point so reached (measured over symmetrize_slow_test's 90
  // mutations: 197 such ends, all reached along their direction, 0.4-8.7 cm, median 2.9; shoulder and centre-front
  // seams that met a strip along the neckline).
  double openEndReach = 10.0;
  double openEndTrim = 1.5; // cm: such an end first loses its axis points this close to it (see the source)
  // A terminal farther from it (a free end inside the domain) moves to the centre of its band's round cap (see
  // band_caps.h): the chordal axis stops beyond the curve's end and free curves grew on every round trip.
  bool fitFreeEnds = true;
  BandCapOptions freeEndCaps;
  double freeEndGap = 2.0; // cm: two free ends closer than this (2 delta_d: their bands overlap) are joined. 0: off
  // A terminal snapped to the middle of a band's flat end at the boundary first loses its axis points within
  // max(flatEndTrim x its distance to that middle, flatEndTrimMin) of it: the axis bends towards the corner of the
  // flat end where it stops, over about a band width. The floor makes the result insensitive to the factor (the
  // factor alone passed only in 2.25-3; with the floor 0-4 give the same curves within noise, see the tests).
  double flatEndTrim = 2.5;
  double flatEndTrimMin = 3.0; // cm
  // The end goes where the distances of the flat end's vertices on the side the curve runs towards put it (there the
  // nearest point of the curve is its end), rather than to the flat end's middle: where a curve meets the boundary at
  // theta the middle is (1 / sin(theta) - 1) deltaD / 2 behind its end (on a grid a 25 degree end slid 0.2-1 cm a
  // trip). false: the middle.
  bool flatEndForward = true;
  double minFragmentLength = 5.0; // cm: free curves and closed loops shorter than this are noise
  // cm^2: panels smaller than this are removed from the field before its band is cut (removeSmallPanels: filled
  // into the band, so the curves around meet in one junction; or, alone in a free loop, with the loop). Patch
  // erosion leaves panels of 6-33 cm^2 that the round trip cannot keep (the band is 2 cm wide: such a panel's positive
  // core is a few cm across and shrinks or closes within a few trips, measured on 25 mutated exemplars); the exemplars'
  // smallest panel is 117 cm^2 (spiral_legs on the real bodies; 152 on the default body). 0: off.
  double minPanelArea = 40.0;
  double spurLength = 8.0;    // cm: terminal curves shorter than this hanging off a junction are removed
  double junctionTrim = 1.0;  // cm: junctions move to the intersection of lines fitted to their branches
  double junctionReach = 4.0; //     between trim and reach from them (reach <= trim: keep centroids)
  // cm: then every junction is fitted to the distances the band's vertices within this radius hold (see
  // fitJunctionsToDistance in the source; 0: off), where they agree with a star of segments within junctionFitMaxRms
  // (root mean square, cm) and the fit moves it at most junctionFitMaxMove.
  double junctionFitRadius = 3.0;
  double junctionFitMaxRms = 0.05;
  double junctionFitMaxMove = 2.0;
  // cm: after smoothing, resampling and fitCurveToDistance, every junction (from the star fit above where it was
  // accepted; the star is refused where branches bend, e.g. through the armpit's fold: 0.19-0.3 cm, and biased where
  // they bend a little) is fitted to the band's distances together with its branches' points within this arc length
  // of it (curved branches; see fitJunctionBranches in the source), where the root mean square difference is at most
  // junctionBranchFitMaxRms cm (fading out to none at twice that). The second differences of each branch's points
  // cost junctionBranchFitSmoothness times their square, and in the refit those of the offsets' change. 0: off.
  double junctionBranchFitLength = 5.0;
  double junctionBranchFitMaxRms = 0.05;
  double junctionBranchFitSmoothness = 0.2;
  // The branch fit's model starts from the axis (or the star fit), whose junction sits up to ~1.5 cm from the fit's
  // (in a T's stem), and it moves the branches' points only across the axis there: a junction or corner it moved by
  // more than 0.02 cm is fitted again from its own fit, up to this many fits in all, and one whose first fit was
  // refused is retried once from it (see fitBranches in FieldToCurves::convert). 1: one fit, no retry.
  int junctionBranchFitPasses = 4;
  // degrees: a corner of a curve (its points turning by more than this between the chords 3 cm before and after) is
  // fitted as a junction of two branches is, and kept as a corner (see cutAtCorners in the source; it needs the
  // branch fits above). 0: off.
  double cornerFitAngle = 50.0;
  DesignFieldOptions field; // the band half-width and trough of the fields converted (their distance is read back)
  // cm: two junctions joined by an axis curve shorter than this are one X junction (bands crossing at a shallow
  // angle spread their junction triangles up to ~4.3 cm apart on the exemplars; the shortest junction-to-junction
  // curve a design keeps is ~6 cm). 0: no merging.
  double xJunctionLength = 5.0;
  // cm: a longer link between two T junctions whose other branches open away from it in Vs (mean angle theta, under
  // 110 degrees) is a split X up to min(splitXLength / sin(theta / 2), splitXMaxLength); see mergeShortLinks. 0: off.
  double splitXLength = 4.5;
  double splitXMaxLength = 10.0;
  // The chordal axis zigzags across the band by a fraction of a mm to a few mm; Eq. (1) bins angles 4.5 degrees
  // wide, so that noise alone costs a design much of its fitness (side_seams F 4.26 -> 2.68 after one round trip with
  // 3 Laplacian passes at 0.5 cm). Laplacian passes remove it but move every point towards its centre of curvature
  // on every trip (6 passes at 3 cm spacing, last session's choice: raglan drifted 0.14 cm mean in 100 trips and kept
  // moving); a local quadratic fit (3 cm half-width) removes the zigzag and leaves a smooth curve where it is. The
  // smoothed axis is resampled at 1.5 cm with the chord compensation of resample() (surface paths are chords of the
  // curve). Measured on the ten exemplars (default body, with the band-edge fix of band_mesh.h), against 6 passes /
  // 3 cm before it: F after 100 trips higher on eight of ten (side_seams 3.40 -> 4.14; lower: raglan 3.38 -> 3.28,
  // spiral_legs 1.57 -> 1.15), the change of trip 2 from trip 1 0.007-0.017 cm (was 0.031-0.044; spiral_legs 0.025).
  int smoothingIterations = 0;     // Laplacian passes over the axis points before projection (0: none)
  double smoothingWeight = 0.5;    // step of each pass, in (0, 1]
  double smoothingHalfWidth = 3.0; // cm: local quadratic regression window (0: none)
  double resampleSpacing = 1.5;    // cm: resample the smoothed axis at this spacing (0 keeps its points)
  bool compensateChords = true;    // move the resampled points out by 2/3 of their chords' sagitta
  // cm: then every resampled point at least curveFitEndGuard (+ curveFitRamp, over which the move fades in) from its
  // curve's ends is moved across the curve to where the band's distances put the curve the field was made from: a
  // parabola fitted to the feet of the band vertices within this radius (at least curveFitMinSide on either side;
  // skipped where their root mean square scatter about it exceeds curveFitMaxRms cm or the move curveFitMaxMove cm).
  // See fitCurveToDistance in the source. 0: off.
  double curveFitRadius = 2.0;
  double curveFitEndGuard = 3.0; // cm
  double curveFitRamp = 2.0;     // cm
  double curveFitMaxRms = 0.05;  // cm
  double curveFitMaxMove = 0.5;  // cm
  int curveFitMinSide = 3;
  JunctionGraphOptions graph;
};

struct FieldToCurvesStats {
  int bandVertices = 0, bandFaces = 0;
  DecimationStats decimation;
  int terminalTriangles = 0, sleeveTriangles = 0, junctionTriangles = 0;
  int prunedBranches = 0, mergedJunctions = 0, mergedLinks = 0, droppedFragments = 0, boundarySnaps = 0,
      failedPaths = 0, skippedPoints = 0;
  int freeEnds = 0, fittedFreeEnds = 0;      // free ends inside the domain, and those moved to their cap's centre
  int joinedFreeEnds = 0;                    // pairs of free ends closer than freeEndGap joined
  int removedPanels = 0;                     // panels under minPanelArea removed (removeSmallPanels)
  int openRuns = 0, openEnds = 0;            // axis runs along the boundary over them cut, curve ends run onto it
  int fittedPoints = 0, unfittedPoints = 0;  // curve points moved by fitCurveToDistance, and those it left alone
  int starFits = 0;                          // junctions fitted as stars (fitJunctionsToDistance)
  int branchFits = 0, refusedBranchFits = 0; // junctions fitted with their branches (fitJunctionBranches), refused
  int corners = 0, cornerFits = 0;           // corners cut (cornerFitAngle) and of them fitted
  // Wall time of each stage (s): band cut, decimation (with Delaunay flips), chordal axis, boundary snaps and
  // junction relocation, smoothing + resampling + projection to the body, surface paths, junction graph and
  // network clean-up (spurs, bubbles, forks, fragments).
  struct Seconds {
    double band = 0, decimation = 0, axis = 0, snaps = 0, projection = 0, paths = 0, cleanup = 0;
    double total() const { return band + decimation + axis + snaps + projection + paths + cleanup; }
  } seconds;
};

struct FieldToCurvesResult {
  CurveNetwork curves;
  FieldToCurvesStats stats;
};

// Holds the body's BVH and path tracer, so repeated conversions on one body share them. Const and thread-safe.
class FieldToCurves {
public:
  explicit FieldToCurves(const Body& body, FieldToCurvesOptions options = {});
  ~FieldToCurves();
  FieldToCurves(const FieldToCurves&) = delete;
  FieldToCurves& operator=(const FieldToCurves&) = delete;

  // Throws Error when field.size() != #V or the field has NaN. A field with no negative vertex gives an empty
  // network.
  FieldToCurvesResult convert(const DesignField& field) const;
  CurveNetwork operator()(const DesignField& field) const { return convert(field).curves; }

  const Body& body() const { return body_; }
  const FieldToCurvesOptions& options() const { return options_; }

private:
  const Body& body_;
  FieldToCurvesOptions options_;
  std::unique_ptr<FaceBvh> bvh_;
  std::unique_ptr<SurfacePathTracer> tracer_;
  std::vector<std::array<int, 2>> boundaryEdges_; // (face, k) of every domain boundary edge
};

} // namespace stylevo
