#pragma once
// The anchor strokes being sketched, with undo / redo (whole-set snapshots: stroke sets are small) and a
// selection. `revision()` changes with every edit so views know when to rebuild.
#include "core/streamlines/anchor_stroke.h"

#include <cstdint>
#include <vector>

namespace stylevo::gui {

class StrokeHistory {
public:
  const StrokeSet& strokes() const { return current_; }
  std::uint64_t revision() const { return revision_; }

  // Every edit records the previous set for undo and clears redo.
  void add(AnchorStroke stroke);
  void remove(int index);          // no-op for an index out of range
  void replace(StrokeSet strokes); // load a file, start from defaults, clear
  void setSymmetry(FieldSymmetry s);
  bool undo();
  bool redo();
  bool canUndo() const { return !undo_.empty(); }
  bool canRedo() const { return !redo_.empty(); }
  // Forget history (new body: old snapshots refer to another surface).
  void reset(StrokeSet strokes = {});

  int selected() const { return selected_; }
  void select(int index) { selected_ = (index >= 0 && index < count()) ? index : -1; }
  int count() const { return static_cast<int>(current_.strokes.size()); }

private:
  void commit(StrokeSet next);

  StrokeSet current_;
  std::vector<StrokeSet> undo_, redo_;
  std::uint64_t revision_ = 0;
  int selected_ = -1;
  static constexpr size_t kMaxUndo = 200;
};

} // namespace stylevo::gui
