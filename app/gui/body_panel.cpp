#include "app/gui/body_panel.h"

#include "app/gui/ui_widgets.h"
#include "core/anatomy/body_measurements.h"

#include <algorithm>
#include <cstdio>

namespace stylevo::gui {

namespace {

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

BodyPanel::BodyPanel(const AppOptions& options) {
  for (int i = 0; i < 4; ++i)
    if (garmentKindName(kGarmentKinds[i]) == options.garment) garmentIndex = i;
  presetIndex = options.preset == "female" ? 0 : 1;
  std::snprintf(bodyPath, sizeof(bodyPath), "%s", options.bodyPath.c_str());
}

void BodyPanel::draw(AppState& app) {
  ImGui::PushID("body");
  const bool building = app.jobs().busy("body");
  const Workspace* ws = app.workspace.get();
  if (ws) ImGui::TextWrapped("%s", ws->description().c_str());
  if (building) ImGui::TextColored(kBusyTextColor, "%s", app.jobs().label("body").c_str());
  if (ws)
    for (const std::string& note : ws->notes()) ImGui::TextDisabled("%s", note.c_str());
  if (ws && !ws->domainError().empty())
    ImGui::TextColored(kErrorTextColor, "No garment domain: %s", ws->domainError().c_str());

  ImGui::SetNextItemWidth(-110);
  app.garment = kGarmentKinds[garmentIndex];
  if (ImGui::Combo("Garment", &garmentIndex, kGarmentLabels, IM_ARRAYSIZE(kGarmentLabels)) && ws &&
      ws->source().kind != BodySource::Kind::Sphere) {
    BodySource src = ws->source(); // same body, another domain
    src.garment = app.garment = kGarmentKinds[garmentIndex];
    app.startWorkspace(src);
  }
  helpMarker("The part of the body the garment covers; strokes and designs live on it. Changing it rebuilds the "
             "domain (strokes and designs on the old domain are dropped).");

  if (ImGui::TreeNodeEx("Generate from measurements", ImGuiTreeNodeFlags_DefaultOpen)) {
    const bool live = app.liveMeasurements();
    const char* presets[] = {"Female", "Male"};
    if (ImGui::Combo("Preset", &presetIndex, presets, 2)) {
      app.bodySource.measurements = presetMeasurements(presetIndex == 0 ? BodyPreset::Female : BodyPreset::Male);
      app.onMeasurementsEdited();
      if (live) app.requestRebuild();
    }
    helpMarker("Average proportions for the preset; the sliders then adjust them.");
    BodyMeasurements& m = app.bodySource.measurements;
    m.preset = presetIndex == 0 ? BodyPreset::Female : BodyPreset::Male;
    const BodyMeasurements* measured = app.shownMeasured();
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
        app.onMeasurementsEdited();
      }
      if (ImGui::IsItemDeactivatedAfterEdit() && live) app.requestRebuild();
      helpMarker(s.help);
      ImGui::PopID();
    }
    if (!app.measurementError.empty()) ImGui::TextColored(kErrorTextColor, "%s", app.measurementError.c_str());
    if (live) {
      if (app.jobs().busy("preview"))
        ImGui::TextColored(kBusyTextColor, "Previewing ... (last %.0f ms)", 1000.0 * app.lastPreviewSeconds);
      else if (app.lastPreviewSeconds > 0)
        ImGui::TextDisabled("Live preview: %.0f ms per update", 1000.0 * app.lastPreviewSeconds);
      if (building)
        ImGui::TextColored(kBusyTextColor, "Rebuilding; strokes and design carry over");
      else if (app.shownPreview)
        disabledWrapped("Preview shown: release the slider to rebuild; drawing resumes on the rebuilt body.");
    } else {
      disabledWrapped("The sliders preview live on a generated body; Generate body makes one.");
    }
    if (ImGui::Button("Generate body", ImVec2(-1, 0))) app.requestRebuild();
    helpMarker("Builds the body at these measurements. On a generated body this happens by itself when a slider is "
               "released; use the button to go from a loaded mesh or the sphere to a generated body.");
    ImGui::TreePop();
  }
  if (ImGui::TreeNodeEx("Open a mesh file", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::SetNextItemWidth(-70);
    ImGui::InputText("##bodypath", bodyPath, sizeof(bodyPath));
    helpMarker("OBJ, PLY, STL, OFF, glTF or GLB; units and up axis are detected.");
    ImGui::SameLine();
    ImGui::BeginDisabled(bodyPath[0] == 0);
    if (ImGui::Button("Open")) {
      BodySource src = app.bodySource;
      if (src.kind != BodySource::Kind::File || src.path != bodyPath) {
        src.landmarksPath.clear(); // another body: the landmarks placed on this one are not its own
        src.placedLandmarks.clear();
      }
      src.kind = BodySource::Kind::File;
      src.path = bodyPath;
      src.garment = kGarmentKinds[garmentIndex];
      app.startWorkspace(src);
    }
    ImGui::EndDisabled();
    ImGui::TreePop();
  }
  ImGui::PopID();
}

} // namespace stylevo::gui
