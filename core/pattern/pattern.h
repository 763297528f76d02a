#pragma once
// Flat pattern pieces of a design (issue 15; paper §5.2 stops at the 3D curves, §5.5 flattens the panels): each
// panel extracted (panel_mesh.h), flattened (flatten.h), rotated so the grain (the body's up, Anatomy::up, mapped
// into the piece) is vertical, reduced by the fabric's stretch, given a cut line (the sew line offset by the seam
// allowance, seam_allowance.h), notches and labels; the seams between pieces are paired with their lengths, and
// the pieces are packed on a fabric sheet (pattern_layout.h).
//
// Coordinates: piece coordinates are cm, +y along the grain; `offset` places a piece on the sheet (sheet = piece +
// offset, y up from the sheet's start, x across the sheet).
#include "core/anatomy/body_measurements.h"
#include "core/anatomy/garment_domain.h"
#include "core/design/design.h"
#include "core/pattern/flatten.h"

#include <map>
#include <string>
#include <vector>

namespace stylevo {

struct PatternOptions {
  FlattenOptions flatten;
  double seamAllowance = 1.0;              // cm, on seams sewn to another piece and on cuts
  double hemAllowance = 1.0;               // cm, on garment edges (neckline, cuffs, hems)
  std::map<int, double> allowanceOverride; // seam id -> cm, for single seams
  bool roundJoins = true;                  // cut line corners: round, else mitred
  double notchEvery = 10.0;                // cm of 3D arc length between notches along a seam (<= 0: junctions only)
  double notchDepth = 0.6;                 // cm into the allowance (at most 80 % of the allowance)
  double reductionAlong = 0.0;             // % smaller along the grain (fabric stretch; wetsuits 5-15)
  double reductionAcross = 0.0;            // % smaller across the grain
  double mirrorTolerance = 2.0;            // cm: a piece whose mirrored centroid is this close to another's is a pair
  double sheetWidth = 150.0;               // cm, the fabric roll
  double gap = 1.0;                        // cm between pieces on the sheet
};

enum class EdgeKind { Seam, Cut, Garment };
std::string edgeKindName(EdgeKind k); // "seam", "cut", "garment"

// A run of a piece's sew line between two junctions, sewn to one edge of another piece (or of itself, for a cut).
struct PieceEdge {
  EdgeKind kind = EdgeKind::Seam;
  int seam = -1;                         // index in Pattern::seams (-1 for a garment edge)
  int otherPiece = -1, otherEdge = -1;   // what it sews to
  int first = 0, count = 0;              // sew line points first .. first + count (cyclic), count segments
  double length3d = 0.0, length2d = 0.0; // cm (2D after stretch reduction)
  double allowance = 0.0;                // cm
};

struct Notch {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();   // on the sew line, piece coordinates
  Eigen::Vector2d direction = Eigen::Vector2d::UnitY(); // unit, outward (into the allowance)
  double depth = 0.6;                                   // cm
  int edge = -1;                                        // PieceEdge index
  double arcLength3d = 0.0;                             // from the seam's start (cm); junction notches: 0 or length
  bool junction = false;
};

struct PatternPiece {
  std::string name;                     // "front left chest"; unique within the pattern
  int panel = -1;                       // PanelSet index
  std::vector<Eigen::Vector2d> sewLine; // closed, counter-clockwise, piece coordinates
  std::vector<Eigen::Vector2d> cutLine; // closed, counter-clockwise: the sew line offset by the allowance
  std::vector<PieceEdge> edges;         // in sew line order
  std::vector<Notch> notches;
  Eigen::Vector2d grainFrom = Eigen::Vector2d::Zero(), grainTo = Eigen::Vector2d::UnitY(); // grain arrow, up
  double grainSpread = 0.0;          // degrees: area-weighted RMS deviation of the local grain from the mean
  std::string quantity = "cut 1";    // or "cut 1 pair"
  int mirrorPiece = -1;              // the other piece of a pair
  double area3d = 0.0, area2d = 0.0; // cm^2 of the panel and of the sew line polygon (after reduction)
  double cutArea = 0.0;              // cm^2 inside the cut line
  PanelDistortion distortion;        // of the flattening (before stretch reduction)
  std::vector<PanelCutPath> cuts;    // cuts made to open a tube into a disc
  // The flattened panel mesh in piece coordinates (for drawing and picking): vertex -> domain vertex (-1: cut
  // point), so a hovered piece can highlight its panel on the body.
  Eigen::MatrixX2d meshUv;
  Eigen::MatrixX3i meshFaces;
  std::vector<int> meshDomainVertex;
  Eigen::Vector2d offset = Eigen::Vector2d::Zero(); // layout: sheet position of the piece origin
  bool turned = false; // the layout turned the piece by 180 degrees (its coordinates are turned; grain arrow down)
  Eigen::Vector2d cutMin = Eigen::Vector2d::Zero(), cutMax = Eigen::Vector2d::Zero(); // cut line bounding box
};

// Two edges sewn together (a == b for the two sides of a cut). Their 3D polylines are the same curve.
struct Seam {
  int pieceA = -1, edgeA = -1, pieceB = -1, edgeB = -1;
  double length3d = 0.0;
  double length2dA = 0.0, length2dB = 0.0; // before stretch reduction (they match within the fit tolerance)
  std::vector<double> notchArcLengths;     // cm from A's start (B runs the other way)
};

struct PatternLayout {
  double sheetWidth = 150.0; // cm
  double length = 0.0;       // cm: the marker length
  double utilisation = 0.0;  // cut areas / (sheetWidth * length)
};

struct PatternInput {
  const GarmentDomain* domain = nullptr; // the design's surface and its anatomy
  const Design* design = nullptr;
  const DesignField* field = nullptr; // the design field on domain->surface
  std::string sizeLabel;              // e.g. "male 175 cm, chest 98, waist 84, hip 98"
};

struct Pattern {
  std::string designName, designId, sizeLabel;
  PatternOptions options;
  std::vector<PatternPiece> pieces;
  std::vector<Seam> seams;
  PatternLayout layout;
  double domainArea = 0.0; // cm^2 of the garment domain
};

// Throws Error "design has no panels" or "panel i (name): ..." when a panel cannot be cut or flattened, or a piece
// is wider than the sheet.
Pattern makePattern(const PatternInput& input, const PatternOptions& options = {});

// Size text from body measurements ("male, height 175 cm, chest 98, waist 84, hip 98").
std::string measurementsLabel(const BodyMeasurements& m);

} // namespace stylevo
