#include "app/gui/stroke_history.h"

namespace stylevo::gui {

void StrokeHistory::commit(StrokeSet next) {
  undo_.push_back(std::move(current_));
  if (undo_.size() > kMaxUndo) undo_.erase(undo_.begin());
  redo_.clear();
  current_ = std::move(next);
  ++revision_;
  select(selected_);
}

void StrokeHistory::add(AnchorStroke stroke) {
  StrokeSet next = current_;
  next.strokes.push_back(std::move(stroke));
  commit(std::move(next));
  selected_ = count() - 1;
}

void StrokeHistory::remove(int index) {
  if (index < 0 || index >= count()) return;
  StrokeSet next = current_;
  next.strokes.erase(next.strokes.begin() + index);
  commit(std::move(next));
  selected_ = -1;
}

void StrokeHistory::replace(StrokeSet strokes) {
  commit(std::move(strokes));
  selected_ = -1;
}

void StrokeHistory::setSymmetry(FieldSymmetry s) {
  if (s == current_.symmetry) return;
  StrokeSet next = current_;
  next.symmetry = s;
  commit(std::move(next));
}

bool StrokeHistory::undo() {
  if (undo_.empty()) return false;
  redo_.push_back(std::move(current_));
  current_ = std::move(undo_.back());
  undo_.pop_back();
  ++revision_;
  select(selected_);
  return true;
}

bool StrokeHistory::redo() {
  if (redo_.empty()) return false;
  undo_.push_back(std::move(current_));
  current_ = std::move(redo_.back());
  redo_.pop_back();
  ++revision_;
  select(selected_);
  return true;
}

void StrokeHistory::reset(StrokeSet strokes) {
  undo_.clear();
  redo_.clear();
  current_ = std::move(strokes);
  selected_ = -1;
  ++revision_;
}

} // namespace stylevo::gui
