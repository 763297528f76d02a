// The drawing tool's editor (app/gui/curve_drawing.h) on a sphere work surface: clicks add snapped points, a point
// snapped onto a curve ends the curve being drawn, edits are undoable and redoable, selection and deletion.
#include "app/gui/curve_drawing.h"

#include "core/mesh/bvh.h"

#include <gtest/gtest.h>

#include <cmath>

namespace stylevo::gui {
namespace {

struct SphereDrawing : ::testing::Test {
  static std::shared_ptr<const Workspace> ws;
  static void SetUpTestSuite() {
    BodySource source;
    source.kind = BodySource::Kind::Sphere;
    ws = Workspace::build(source, nullptr, false);
  }
  static void TearDownTestSuite() { ws.reset(); }
  // The surface point nearest the direction (x, y, z) from the sphere's centre, on its radius.
  SurfacePoint at(double x, double y, double z) const {
    const Body& s = ws->surface();
    const Eigen::Vector3d c = 0.5 * (s.bboxMin() + s.bboxMax());
    const double r = 0.5 * (s.bboxMax() - s.bboxMin()).x();
    return ws->surfaceBvh().closestPoint(c + r * Eigen::Vector3d(x, y, z).normalized()).point;
  }
};
std::shared_ptr<const Workspace> SphereDrawing::ws;

TEST_F(SphereDrawing, ClicksDrawCurvesThatEndWhereTheySnap) {
  CurveDrawing d;
  d.begin(ws);
  ASSERT_TRUE(d.started());
  const auto r0 = d.revision();
  // A meridian arc through three points: stays the curve being drawn (no snapping, far from everything).
  ASSERT_TRUE(d.addPoint(at(0, 1, 0.2), 0.5));
  ASSERT_TRUE(d.addPoint(at(0, 0.2, 1), 0.5));
  ASSERT_TRUE(d.addPoint(at(0, -1, 0.2), 0.5));
  EXPECT_EQ(d.activeCurve(), 0);
  EXPECT_GT(d.revision(), r0);
  d.finishCurve();
  EXPECT_EQ(d.activeCurve(), -1);
  // A second curve from the side to a point next to the first curve's middle: that point snaps, the curve ends.
  ASSERT_TRUE(d.addPoint(at(1, 0, 0), 0.5));
  EXPECT_EQ(d.activeCurve(), 1);
  const Snap snap = d.snap(at(0.02, 0.2, 1), 1.0);
  EXPECT_NE(snap.kind, SnapKind::None);
  ASSERT_TRUE(d.addPoint(at(0.02, 0.2, 1), 1.0));
  EXPECT_EQ(d.activeCurve(), -1) << "a snapped point ends the curve";
  const CurveNetwork net = d.network();
  // The first curve is split where the second meets it: a T junction, three curves, three free ends.
  EXPECT_EQ(net.numJunctions(), 1);
  EXPECT_EQ(net.numCurves(), 3);
  EXPECT_EQ(net.numTerminals(), 3);
}

TEST_F(SphereDrawing, UndoRedoSelectMoveAndDelete) {
  CurveDrawing d;
  d.begin(ws);
  ASSERT_TRUE(d.addPoint(at(1, 0, 0), 0.1));
  ASSERT_TRUE(d.addPoint(at(0, 0, 1), 0.1));
  ASSERT_TRUE(d.addPoint(at(-1, 0, 0), 0.1));
  d.finishCurve();
  EXPECT_EQ(d.sketch().numPoints(), 3);
  // The same point twice cannot be joined: refused with a reason, nothing changes.
  ASSERT_TRUE(d.addPoint(at(0, 1, 0), 0.1));
  std::string error;
  EXPECT_FALSE(d.addPoint(at(0, 1, 0), 0.1, &error));
  EXPECT_FALSE(error.empty());
  EXPECT_EQ(d.sketch().numPoints(), 4);
  d.finishCurve(); // a one-point curve is dropped
  EXPECT_EQ(d.sketch().curves.size(), 1u);
  EXPECT_TRUE(d.undo()); // back to the one-point curve being drawn
  EXPECT_EQ(d.sketch().curves.size(), 2u);
  EXPECT_EQ(d.activeCurve(), 1);
  EXPECT_TRUE(d.undo());
  EXPECT_EQ(d.sketch().curves.size(), 1u);
  EXPECT_TRUE(d.redo());
  EXPECT_TRUE(d.redo());
  EXPECT_FALSE(d.redo());
  EXPECT_EQ(d.sketch().curves.size(), 1u);

  // Select the middle point and move it up; then delete it: the ends are joined again.
  ASSERT_TRUE(d.select(at(0, 0.01, 1), 1.0));
  EXPECT_EQ(d.selectedCurve(), 0);
  EXPECT_EQ(d.selectedPoint(), 1);
  ASSERT_TRUE(d.moveSelected(at(0, 0.5, 1), 0.1));
  const Body& s = ws->surface();
  const Eigen::Vector3d moved = s.position(d.sketch().curves[0].points[1]);
  EXPECT_GT(moved.y() - 0.5 * (s.bboxMin() + s.bboxMax()).y(), 0.0);
  ASSERT_TRUE(d.deleteSelected());
  EXPECT_EQ(d.sketch().curves[0].points.size(), 2u);
  EXPECT_EQ(d.sketch().curves[0].spans.size(), 1u);
  EXPECT_FALSE(d.deleteSelected()) << "nothing selected any more";
  EXPECT_FALSE(d.select(at(0, -1, 0), 0.1)) << "no point there";
  EXPECT_TRUE(d.undo()); // the deleted point is back
  EXPECT_EQ(d.sketch().curves[0].points.size(), 3u);
  ASSERT_TRUE(d.select(at(1, 0, 0), 0.5));
  ASSERT_TRUE(d.deleteSelectedCurve());
  EXPECT_TRUE(d.sketch().curves.empty());
  EXPECT_TRUE(d.network().empty());
  d.clear();
  EXPECT_FALSE(d.started());
  EXPECT_FALSE(d.canUndo());
}

} // namespace
} // namespace stylevo::gui
