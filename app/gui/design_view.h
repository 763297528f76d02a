#pragma once
// What the app shows of a design and of the streamline field, and the (GL-free) work that prepares them off the UI
// thread: a design file or exemplar on a workspace (field from the file or from the curves, panels), the open
// design carried to a rebuilt body of the same connectivity, the field solved and traced for a stroke set.
#include "app/gui/workspace.h"
#include "core/design/design.h"
#include "core/design/panels.h"
#include "core/streamlines/direction_field.h"
#include "core/streamlines/streamline_tracer.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace stylevo::gui {

// The traced field for one revision of the strokes.
struct FieldResult {
  std::shared_ptr<const Workspace> workspace; // the surface it was solved on (results for a replaced body are dropped)
  std::uint64_t revision = 0;
  DirectionField field;
  std::vector<SurfacePolyline> streamlines;
  double seconds = 0.0;
};

// An open design prepared for display: its field (from the file or computed from the curves) and panels.
struct DesignView {
  std::shared_ptr<const Workspace> workspace;
  std::string path;     // file, or "exemplar <name>"
  std::string exemplar; // recipe name when it is an exemplar
  Design design;
  DesignField field;
  PanelSet panels;
};

// Field (from the design when it fits the surface, else computed from its curves) and panels of `design` on the
// workspace surface. Throws InputError(label) for a design with neither curves nor a usable field.
DesignView finishDesign(std::shared_ptr<const Workspace> ws, Design design, const std::string& label);
// A design file for this workspace's surface. Throws InputError naming the file.
DesignView prepareDesign(std::shared_ptr<const Workspace> ws, const std::string& path);
// An exemplar recipe on this body: the stored assets/designs/<name>.json when it fits the surface, else built from
// the domain's anatomy. Throws Error without a garment domain.
DesignView prepareExemplar(std::shared_ptr<const Workspace> ws, const std::string& name);
// The open design moved to a rebuilt body of the same connectivity: the same curves (face + barycentric
// coordinates), their field and panels recomputed on the new surface.
DesignView carryDesign(std::shared_ptr<const Workspace> ws, Design design, std::string label, std::string exemplar);

// The direction field of `strokes` on the workspace surface and its streamlines (none without strokes). With a
// `previous` field of this surface, an edit from it (DirectionFieldSolver::solveEdit, no back-substitution); else the
// full solve.
FieldResult solveField(std::shared_ptr<const Workspace> ws, const StrokeSet& strokes, std::uint64_t revision,
                       const TraceOptions& trace, const DirectionField* previous = nullptr);

} // namespace stylevo::gui
