// The side panel and status bar of the viewer (one function per panel, over the state it edits).
#include "app/gui/viewer.h"

#include "core/anatomy/body_measurements.h"
#include "core/design/exemplars.h"

#include <GLFW/glfw3.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <imgui.h>

namespace stylevo::gui {

namespace {

void helpMarker(const char* text) {
  ImGui::SameLine();
  ImGui::TextDisabled("(?)");
  if (ImGui::IsItemHovered()) {
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 30.0f);
    ImGui::TextUnformatted(text);
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
  }
}

void disabledWrapped(const char* text) {
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("%s", text);
  ImGui::PopStyleColor();
}

const char* kGarmentLabels[] = {"Full suit", "Shorty", "Rash guard", "Leggings"};
const GarmentKind kGarmentKinds[] = {GarmentKind::FullSuit, GarmentKind::Shorty, GarmentKind::RashGuard,
                                     GarmentKind::Leggings};

struct MeasurementSlider {
  const char* label;
  double BodyMeasurements::*field;
  float lo, hi;
  const char* help;
};

const MeasurementSlider kSliders[] = {
    {"Height", &BodyMeasurements::height, 140.0f, 210.0f, "Top of the head to the floor, cm."},
    {"Chest / bust", &BodyMeasurements::chest, 70.0f, 140.0f, "Tape girth at the fullest part of the chest, cm."},
    {"Waist", &BodyMeasurements::waist, 55.0f, 130.0f, "Smallest torso girth between hips and chest, cm."},
    {"Hip", &BodyMeasurements::hip, 75.0f, 140.0f, "Largest torso girth over the buttocks, cm."},
    {"Thigh", &BodyMeasurements::thigh, 40.0f, 80.0f, "Girth of the leg 4 cm below the crotch, cm."},
    {"Neck", &BodyMeasurements::neck, 28.0f, 50.0f, "Neck girth 2 cm above the neck base, cm."},
    {"Shoulder width", &BodyMeasurements::shoulderWidth, 30.0f, 50.0f, "Shoulder point to shoulder point, cm."},
    {"Arm length", &BodyMeasurements::armLength, 45.0f, 70.0f, "Shoulder point to wrist, cm."},
    {"Inseam", &BodyMeasurements::inseam, 60.0f, 100.0f, "Crotch height above the floor, cm."},
};

} // namespace

void Viewer::drawUi() {
  ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImVec2(panelWidth_, io.DisplaySize.y));
  ImGui::Begin("stylevo", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoBringToFrontOnFocus);
  ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.95f, 0.96f, 1.0f, 1.0f));
  ImGui::SetWindowFontScale(1.25f);
  ImGui::TextUnformatted("stylevo");
  ImGui::SetWindowFontScale(1.0f);
  ImGui::PopStyleColor();
  ImGui::SameLine();
  ImGui::TextDisabled("styling curves for tight-fitting garments");
  if (ImGui::CollapsingHeader("Body", ImGuiTreeNodeFlags_DefaultOpen)) drawBodyPanel();
  if (ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen)) drawViewPanel();
  if (ImGui::CollapsingHeader("Anchor streamlines", ImGuiTreeNodeFlags_DefaultOpen)) drawStrokesPanel();
  if (ImGui::CollapsingHeader("Design", ImGuiTreeNodeFlags_DefaultOpen)) drawDesignPanel();
  ImGui::End();
  drawStatusBar();
}

void Viewer::drawBodyPanel() {
  ImGui::PushID("body");
  const bool busy = workspaceJob_.valid();
  if (workspace_) ImGui::TextWrapped("%s", workspace_->description().c_str());
  if (busy) ImGui::TextColored(ImVec4(1.0f, 0.75f, 0.3f, 1.0f), "%s", workspaceStatus_.c_str());
  if (workspace_)
    for (const std::string& note : workspace_->notes()) ImGui::TextDisabled("%s", note.c_str());
  if (workspace_ && !workspace_->domainError().empty())
    ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "No garment domain: %s", workspace_->domainError().c_str());

  ImGui::SetNextItemWidth(-110);
  ImGui::BeginDisabled(busy);
  if (ImGui::Combo("Garment", &garmentIndex_, kGarmentLabels, IM_ARRAYSIZE(kGarmentLabels)) && workspace_ &&
      workspace_->source().kind != BodySource::Kind::Sphere) {
    BodySource src = workspace_->source(); // same body, another domain
    src.garment = kGarmentKinds[garmentIndex_];
    startWorkspace(src);
  }
  ImGui::EndDisabled();
  helpMarker("The part of the body the garment covers; strokes and designs live on it. Changing it rebuilds the "
             "domain (strokes and designs on the old domain are dropped).");

  if (ImGui::TreeNodeEx("Generate from measurements", ImGuiTreeNodeFlags_DefaultOpen)) {
    const bool live = liveMeasurements();
    const char* presets[] = {"Female", "Male"};
    if (ImGui::Combo("Preset", &presetIndex_, presets, 2)) {
      bodySource_.measurements = presetMeasurements(presetIndex_ == 0 ? BodyPreset::Female : BodyPreset::Male);
      onMeasurementsEdited();
      if (live) requestRebuild();
    }
    helpMarker("Average proportions for the preset; the sliders then adjust them.");
    BodyMeasurements& m = bodySource_.measurements;
    m.preset = presetIndex_ == 0 ? BodyPreset::Female : BodyPreset::Male;
    const BodyMeasurements* measured = shownMeasured();
    for (const MeasurementSlider& s : kSliders) {
      ImGui::PushID(s.label);
      float v = float(m.*(s.field));
      // The value asked for, and the one measured on the body shown (the generator hits girths within ~2 %).
      char format[64];
      if (measured)
        std::snprintf(format, sizeof(format), "%%.1f cm  (measured %.1f)", measured->*(s.field));
      else
        std::snprintf(format, sizeof(format), "%%.1f cm");
      // Limits: the slider's own, narrowed to what the generator accepts with the other measurements kept
      // (several ranges are relative: waist to chest, chest to height, ...), so a drag never leaves them.
      float lo = s.lo, hi = s.hi;
      const MeasurementRange range = supportedRange(m, s.field);
      if (range.lo <= range.hi) {
        lo = std::max(lo, float(range.lo + 0.01));
        hi = std::min(hi, float(range.hi - 0.01));
        if (lo > hi) lo = hi = float(0.5 * (range.lo + range.hi));
      }
      ImGui::SetNextItemWidth(-130);
      if (ImGui::SliderFloat(s.label, &v, lo, hi, format, ImGuiSliderFlags_AlwaysClamp)) {
        m.*(s.field) = v;
        onMeasurementsEdited();
      }
      if (ImGui::IsItemDeactivatedAfterEdit() && live) requestRebuild();
      helpMarker(s.help);
      ImGui::PopID();
    }
    if (!measurementError_.empty())
      ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", measurementError_.c_str());
    if (live) {
      if (previewJob_.valid() || previewWanted_)
        ImGui::TextColored(ImVec4(1.0f, 0.75f, 0.3f, 1.0f), "Previewing ... (last %.0f ms)",
                           1000.0 * lastPreviewSeconds_);
      else if (lastPreviewSeconds_ > 0)
        ImGui::TextDisabled("Live preview: %.0f ms per update", 1000.0 * lastPreviewSeconds_);
      if (busy || pendingSource_)
        ImGui::TextColored(ImVec4(1.0f, 0.75f, 0.3f, 1.0f), "Rebuilding; strokes and design carry over");
      else if (shownPreview_)
        disabledWrapped("Preview shown: release the slider to rebuild; drawing resumes on the rebuilt body.");
    } else {
      disabledWrapped("The sliders preview live on a generated body; Generate body makes one.");
    }
    if (ImGui::Button("Generate body", ImVec2(-1, 0))) requestRebuild();
    helpMarker("Builds the body at these measurements. On a generated body this happens by itself when a slider is "
               "released; use the button to go from a loaded mesh or the sphere to a generated body.");
    ImGui::TreePop();
  }
  if (ImGui::TreeNodeEx("Open a mesh file", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::SetNextItemWidth(-70);
    ImGui::InputText("##bodypath", bodyPathBuf_, sizeof(bodyPathBuf_));
    helpMarker("OBJ, PLY, STL, OFF, glTF or GLB; units and up axis are detected.");
    ImGui::SameLine();
    ImGui::BeginDisabled(busy || bodyPathBuf_[0] == 0);
    if (ImGui::Button("Open")) {
      BodySource src = bodySource_;
      src.kind = BodySource::Kind::File;
      src.path = bodyPathBuf_;
      src.garment = kGarmentKinds[garmentIndex_];
      startWorkspace(src);
    }
    ImGui::EndDisabled();
    ImGui::TreePop();
  }
  ImGui::PopID();
}

void Viewer::drawViewPanel() {
  ImGui::PushID("view");
  const float w = (ImGui::GetContentRegionAvail().x - 4 * ImGui::GetStyle().ItemSpacing.x) / 5.0f;
  if (ImGui::Button("Front", ImVec2(w, 0))) camera_.setView(render::ViewPreset::Front), fitView();
  ImGui::SameLine();
  if (ImGui::Button("Back", ImVec2(w, 0))) camera_.setView(render::ViewPreset::Back), fitView();
  ImGui::SameLine();
  if (ImGui::Button("Side", ImVec2(w, 0))) camera_.setView(render::ViewPreset::Side), fitView();
  ImGui::SameLine();
  if (ImGui::Button("Top", ImVec2(w, 0))) camera_.setView(render::ViewPreset::Top), fitView();
  ImGui::SameLine();
  if (ImGui::Button("Fit", ImVec2(w, 0))) fitView();
  ImGui::Checkbox("Wireframe", &renderOptions_.wireframe);
  ImGui::SameLine();
  ImGui::Checkbox("Shadows", &renderOptions_.shadows);
  ImGui::SameLine();
  ImGui::Checkbox("Ground", &renderOptions_.ground);
  bool changed = false;
  changed |= ImGui::Checkbox("Domain boundary", &showBoundary_);
  ImGui::SameLine();
  changed |= ImGui::Checkbox("Streamlines", &showStreamlines_);
  changed |= ImGui::Checkbox("Field crosses", &showCrosses_);
  helpMarker("Short crosses per face showing the interpolated 4-direction field.");
  ImGui::SameLine();
  changed |= ImGui::Checkbox("Strokes", &showStrokes_);
  ImGui::SameLine();
  changed |= ImGui::Checkbox("Curves", &showCurves_);
  if (changed) overlaysDirty_ = true;
  int coloring = static_cast<int>(coloring_);
  const char* modes[] = {"Garment domain", "Design panels", "Design field"};
  ImGui::SetNextItemWidth(-110);
  if (ImGui::Combo("Surface", &coloring, modes, 3)) {
    coloring_ = static_cast<SurfaceColoring>(coloring);
    colorsDirty_ = true;
  }
  helpMarker("Colour the garment by its domain, the open design's panels, or the design field (blue: band around "
             "the curves, orange: panel interiors) with its zero contour.");
  ImGui::TextDisabled("Left drag: %s | right drag: orbit | middle / shift-drag: pan | wheel: zoom",
                      sketchMode_ ? "draw" : "orbit");
  ImGui::PopID();
}

void Viewer::drawStrokesPanel() {
  ImGui::PushID("strokes");
  ImGui::Checkbox("Draw strokes with the left mouse button", &sketchMode_);
  helpMarker("Drag on the body to draw an anchor streamline that hugs the surface. Click a stroke to select it. "
             "Keys: D toggles drawing, Delete removes the selection, Ctrl+Z / Ctrl+Y undo and redo.");
  ImGui::Text("%d strokes", strokes_.count());
  if (strokes_.selected() >= 0) {
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(1.0f, 0.9f, 0.2f, 1.0f), "(stroke %d selected)", strokes_.selected() + 1);
  }
  const float w = (ImGui::GetContentRegionAvail().x - 3 * ImGui::GetStyle().ItemSpacing.x) / 4.0f;
  ImGui::BeginDisabled(!strokes_.canUndo());
  if (ImGui::Button("Undo", ImVec2(w, 0)) && strokes_.undo()) requestField(), overlaysDirty_ = true;
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!strokes_.canRedo());
  if (ImGui::Button("Redo", ImVec2(w, 0)) && strokes_.redo()) requestField(), overlaysDirty_ = true;
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(strokes_.selected() < 0);
  if (ImGui::Button("Delete", ImVec2(w, 0)))
    strokes_.remove(strokes_.selected()), requestField(), overlaysDirty_ = true;
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(strokes_.count() == 0);
  if (ImGui::Button("Clear", ImVec2(w, 0)))
    strokes_.replace(StrokeSet{{}, strokes_.strokes().symmetry}), requestField(), overlaysDirty_ = true;
  ImGui::EndDisabled();
  if (ImGui::Button("Start from the default streamlines", ImVec2(-1, 0))) loadDefaultStrokes();
  ImGui::SetNextItemWidth(-120);
  ImGui::InputText("##strokespath", strokesPathBuf_, sizeof(strokesPathBuf_));
  ImGui::SameLine();
  if (ImGui::Button("Load")) openStrokes(strokesPathBuf_);
  ImGui::SameLine();
  if (ImGui::Button("Save")) saveStrokes(strokesPathBuf_);
  int sym = strokes_.strokes().symmetry == FieldSymmetry::Four ? 0 : 1;
  const char* syms[] = {"4-direction (cross) field", "2-direction (line) field"};
  ImGui::SetNextItemWidth(-110);
  if (ImGui::Combo("Symmetry", &sym, syms, 2)) {
    strokes_.setSymmetry(sym == 0 ? FieldSymmetry::Four : FieldSymmetry::Two);
    requestField();
  }
  helpMarker("Eq. (1) scores a direction modulo 90 degrees, so the default field is a 4-direction field.");
  float sep = float(traceOptions_.separation);
  ImGui::SetNextItemWidth(-110);
  if (ImGui::SliderFloat("Spacing", &sep, 1.5f, 8.0f, "%.1f cm")) traceOptions_.separation = sep;
  if (ImGui::IsItemDeactivatedAfterEdit()) requestField();
  helpMarker("Distance between traced streamlines.");
  if (fieldJob_.valid() || fieldWanted_) {
    ImGui::TextColored(ImVec4(1.0f, 0.75f, 0.3f, 1.0f), "Solving the field ...");
  } else if (field_) {
    ImGui::TextDisabled("field: %zu streamlines, %d iterations, stroke error %.2f deg, %.2f s",
                        field_->streamlines.size(), field_->field.iterations, field_->field.maxStrokeErrorDegrees,
                        field_->seconds);
  }
  ImGui::PopID();
}

void Viewer::drawDesignPanel() {
  ImGui::PushID("design");
  ImGui::SetNextItemWidth(-70);
  ImGui::InputText("##designpath", designPathBuf_, sizeof(designPathBuf_));
  helpMarker("A stylevo design file (JSON) for this body's garment domain.");
  ImGui::SameLine();
  ImGui::BeginDisabled(!workspace_ || designPathBuf_[0] == 0);
  if (ImGui::Button("Open")) openDesign(designPathBuf_);
  ImGui::EndDisabled();
  {
    const auto& catalogue = exemplarCatalogue();
    std::vector<const char*> names;
    for (const ExemplarInfo& e : catalogue) names.push_back(e.name.c_str());
    exemplarIndex_ = std::clamp(exemplarIndex_, 0, std::max(0, static_cast<int>(names.size()) - 1));
    ImGui::SetNextItemWidth(-70);
    ImGui::Combo("##exemplar", &exemplarIndex_, names.data(), static_cast<int>(names.size()));
    helpMarker("The ten exemplar recipes (paper Sec. 5), built from this body's anatomy.");
    ImGui::SameLine();
    ImGui::BeginDisabled(!workspace_ || !workspace_->domain() || names.empty() || designJob_.valid());
    if (ImGui::Button("Show")) openExemplar(catalogue[exemplarIndex_].name);
    ImGui::EndDisabled();
  }
  if (designJob_.valid()) ImGui::TextColored(ImVec4(1.0f, 0.75f, 0.3f, 1.0f), "Preparing the design ...");
  if (design_) {
    const Design& d = design_->design;
    ImGui::Text("%s", d.name.empty() ? design_->path.c_str() : d.name.c_str());
    ImGui::Text("%d curves, %d junctions, %d panels", d.curves.numCurves(), d.curves.numJunctions(),
                design_->panels.count());
    if (fitness_) {
      ImGui::Text("Fitness F = %.3f", fitness_->F);
      helpMarker("Eq. (2) against the current streamline field; a perfect design scores about 5.32.");
      ImGui::SameLine();
      ImGui::TextDisabled("(L = %.0f cm)", fitness_->totalLength);
      std::vector<float> h(fitness_->histogram.begin(), fitness_->histogram.end());
      char overlay[64];
      std::snprintf(overlay, sizeof(overlay), "E(l) in [0, pi/4], %zu bins", h.size());
      // Paper Fig. 4: share of the curve length per bin of the segment score E(l), from 0 (aligned with the field
      // modulo 90 degrees) to pi/4 (diagonal to it).
      const float width = ImGui::GetContentRegionAvail().x;
      const float top = h.empty() ? 1.0f : std::max(0.25f, *std::max_element(h.begin(), h.end()) * 1.1f);
      ImGui::PlotHistogram("##hist", h.data(), static_cast<int>(h.size()), 0, overlay, 0.0f, top, ImVec2(width, 110));
      ImGui::TextDisabled("E(l) = 0");
      ImGui::SameLine(width - ImGui::CalcTextSize("pi/4").x);
      ImGui::TextDisabled("pi/4");
      ImGui::TextDisabled("left F = %.3f, right F = %.3f", fitness_->leftF, fitness_->rightF);
    } else if (d.fitness) {
      ImGui::Text("Fitness (stored) F = %.3f", *d.fitness);
    } else {
      ImGui::TextDisabled("Fitness appears once the streamline field is solved.");
    }
    if (ImGui::Button("Close design", ImVec2(-1, 0))) {
      design_.reset();
      fitness_.reset();
      colorsDirty_ = overlaysDirty_ = true;
    }
  } else {
    ImGui::TextDisabled("No design open.");
  }
  ImGui::PopID();
}

void Viewer::drawStatusBar() {
  ImGuiIO& io = ImGui::GetIO();
  const float h = 26.0f;
  ImGui::SetNextWindowPos(ImVec2(panelWidth_, io.DisplaySize.y - h));
  ImGui::SetNextWindowSize(ImVec2(io.DisplaySize.x - panelWidth_, h));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(10, 5));
  ImGui::Begin("status", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoTitleBar |
                   ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoSavedSettings);
  if (!message_.empty()) {
    ImGui::TextColored(messageIsError_ ? ImVec4(1.0f, 0.45f, 0.4f, 1.0f) : ImVec4(0.7f, 0.85f, 0.7f, 1.0f), "%s",
                       message_.c_str());
  } else {
    ImGui::TextDisabled("Ready");
  }
  ImGui::End();
  ImGui::PopStyleVar();
}

} // namespace stylevo::gui
