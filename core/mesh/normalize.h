#pragma once
// Normalising a loaded body: units to centimetres from its height, up axis to +Y and, when the feet tell it,
// front to +Z. The transform is a uniform scale times a proper rotation (an axis permutation with signs), so face
// orientation is preserved. Nothing is translated.
//
// Units: an adult is 1.4 to 2.1 m tall whatever the file's unit, and the ranges of m, dm, cm, mm and inches do not
// overlap, so the extent along the up axis picks the unit. A mesh whose height fits no unit (a test sphere, a
// hand) is kept as it is (taken as centimetres) with a warning.
//
// Up axis (chooseUpAxis, the one rule the loader and anatomy detection share): the longest bounding-box extent,
// unless another extent is within 40 % of it (a T-pose arm span is about the height, often longer; a T-pose without
// head and feet is 0.8 of its height, and its span outreaches it by a third). Then the ends are compared: the
// pieces of surface crossing thin bands at 6, 10, 14, 20, 25 and 30 % of the extent from either end (two legs
// against the head, neck or trunk along the height; an arm against an arm along the span; ears or fingers change
// a level or two). The longest stays unless its ends differ at fewer than half the levels and another's differ at
// half or more; else the longest is kept with a warning.
// Its sign: the bottom is the end whose bands at those six levels are cut into exactly two pieces (the legs) at
// three levels more than the other end's; when that is not clear, the bottom slab (feet, two of them, pointing
// forward) spreads wider than the top slab (the head); when the slabs do not tell (ratio within 25 %), the area
// centroid, which sits above mid-height on a human, decides; when none does, the file's sign is kept.
// Front: the toes. The lowest slab's centroid lies ahead of the shins' centroid along the shorter horizontal
// axis; when the offset is under 1 % of the height the front is left as it is (for anatomy to decide).
#include <Eigen/Dense>

#include <string>
#include <vector>

namespace stylevo {

enum class Units { Auto, None, Metre, Decimetre, Centimetre, Millimetre, Inch };

// "auto", "none", "m", "dm", "cm", "mm", "in" (also "inch", "inches", "metre", "meter", ...). Throws Error.
Units parseUnits(const std::string& name);
std::string unitsName(Units units);
// Centimetres per file unit (1 for None and Auto).
double centimetresPer(Units units);

struct NormalizeOptions {
  Units units = Units::Auto; // Auto: detect from the height; None: no scaling
  bool detectUp = true;      // false: keep the axes as they are
};

struct NormalizeResult {
  Units unit = Units::None;  // the unit applied (None when no scale was applied)
  bool unitDetected = false; // the unit came from the height, not from the options
  double scale = 1.0;        // centimetres per file unit, as applied
  std::string upAxis = "+Y"; // file axis that became +Y, e.g. "+Z", "-X"
  std::string frontAxis;     // file axis that became +Z, or "" when the front could not be told
  bool upConfident = false;  // the up sign came from the slab or centroid test, not the default
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity(); // new = scale * rotation * old
  double heightCm = 0.0;                                  // extent along the new Y
  std::vector<std::string> warnings;
};

// Which axis is up, by the rule above, and what its ends are cut into (the evidence for its sign).
struct UpAxisChoice {
  int axis = 1;           // 0, 1, 2: X, Y, Z
  std::string rivals;     // the other axes whose extent is within kUpRivalRatio of the longest, e.g. "XZ"; "" none
  bool ambiguous = false; // there were rivals and no axis had distinct ends: `axis` is the longest
  // Along `axis`, per end (low: its minimum, high: its maximum): at how many of the six levels the band is cut into
  // exactly two pieces (the legs), and the pieces at the three levels nearest the end (6, 10 and 14 %) summed.
  int lowTwo = 0, highTwo = 0, lowPieces = 0, highPieces = 0;
};
// A rival's extent is at least this fraction of the longest.
constexpr double kUpRivalRatio = 0.6;
// Faces enter the band pieces; without faces the longest axis is taken.
UpAxisChoice chooseUpAxis(const Eigen::MatrixX3d& positions, const Eigen::MatrixX3i& faces);

// Transforms positions (#V by 3) in place. Faces only enter the area centroid.
NormalizeResult normalizeBody(Eigen::MatrixX3d& positions, const Eigen::MatrixX3i& faces,
                              const NormalizeOptions& options = {});

} // namespace stylevo
