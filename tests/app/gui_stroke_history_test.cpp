// StrokeHistory (app/gui/stroke_history.h): undo / redo of whole stroke sets, selection, revisions.
#include "app/gui/stroke_history.h"

#include <gtest/gtest.h>

namespace {

using stylevo::AnchorStroke;
using stylevo::FaceSegment;
using stylevo::FieldSymmetry;
using stylevo::StrokeSet;
using stylevo::gui::StrokeHistory;

AnchorStroke strokeOnFace(int face) {
  AnchorStroke s;
  s.segments.push_back(FaceSegment{face, Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0)});
  return s;
}

std::vector<int> faces(const StrokeHistory& h) {
  std::vector<int> out;
  for (const AnchorStroke& s : h.strokes().strokes) out.push_back(s.segments.front().face);
  return out;
}

TEST(StrokeHistory, UndoRedoWalksBackAndForthThroughEdits) {
  StrokeHistory h;
  EXPECT_FALSE(h.canUndo());
  EXPECT_FALSE(h.canRedo());
  h.add(strokeOnFace(1));
  h.add(strokeOnFace(2));
  h.add(strokeOnFace(3));
  EXPECT_EQ(faces(h), (std::vector<int>{1, 2, 3}));
  h.remove(1);
  EXPECT_EQ(faces(h), (std::vector<int>{1, 3}));
  ASSERT_TRUE(h.undo());
  EXPECT_EQ(faces(h), (std::vector<int>{1, 2, 3}));
  ASSERT_TRUE(h.undo());
  EXPECT_EQ(faces(h), (std::vector<int>{1, 2}));
  ASSERT_TRUE(h.redo());
  ASSERT_TRUE(h.redo());
  EXPECT_EQ(faces(h), (std::vector<int>{1, 3}));
  EXPECT_FALSE(h.redo());
  // Undo everything, back to the empty set; a new edit then clears the redo branch.
  while (h.undo()) {
  }
  EXPECT_EQ(h.count(), 0);
  EXPECT_TRUE(h.canRedo());
  h.add(strokeOnFace(7));
  EXPECT_FALSE(h.canRedo());
  EXPECT_EQ(faces(h), (std::vector<int>{7}));
}

TEST(StrokeHistory, RevisionChangesWithEveryEditAndSelectionStaysValid) {
  StrokeHistory h;
  const auto r0 = h.revision();
  h.add(strokeOnFace(1));
  EXPECT_EQ(h.selected(), 0); // a new stroke is selected
  h.add(strokeOnFace(2));
  EXPECT_EQ(h.selected(), 1);
  const auto r1 = h.revision();
  EXPECT_GT(r1, r0);
  h.undo();
  EXPECT_GT(h.revision(), r1);
  EXPECT_EQ(h.count(), 1);
  EXPECT_EQ(h.selected(), -1); // stroke 1 no longer exists
  h.select(5);
  EXPECT_EQ(h.selected(), -1);
  h.select(0);
  EXPECT_EQ(h.selected(), 0);
  h.remove(9); // out of range: no edit
  EXPECT_EQ(h.count(), 1);
  const auto before = h.revision();
  h.setSymmetry(FieldSymmetry::Two);
  EXPECT_EQ(h.strokes().symmetry, FieldSymmetry::Two);
  EXPECT_GT(h.revision(), before);
  h.undo();
  EXPECT_EQ(h.strokes().symmetry, FieldSymmetry::Four);
}

TEST(StrokeHistory, ReplaceIsUndoableResetIsNot) {
  StrokeHistory h;
  h.add(strokeOnFace(1));
  StrokeSet loaded;
  loaded.strokes = {strokeOnFace(4), strokeOnFace(5)};
  h.replace(loaded);
  EXPECT_EQ(faces(h), (std::vector<int>{4, 5}));
  ASSERT_TRUE(h.undo());
  EXPECT_EQ(faces(h), (std::vector<int>{1}));
  h.reset(loaded);
  EXPECT_EQ(faces(h), (std::vector<int>{4, 5}));
  EXPECT_FALSE(h.canUndo());
  EXPECT_FALSE(h.canRedo());
}

} // namespace
