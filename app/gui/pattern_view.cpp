#include "app/gui/pattern_view.h"

#include "app/gui/design_export.h"
#include "app/gui/ui_widgets.h"
#include "core/util/error.h"
#include "render/body_geometry.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace stylevo::gui {

namespace {

// What the job hands back: the pattern and the work-surface vertex -> panel labels (band vertices spread to their
// nearest panel, as the viewport colours them).
struct PatternJobResult {
  std::shared_ptr<const Pattern> pattern;
  std::vector<int> vertexPanel;
  std::string error;
};

ImU32 toImU32(const glm::vec4& c) {
  return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, c.a));
}

glm::vec4 mix(const glm::vec4& a, const glm::vec4& b, float t) {
  return a + (b - a) * t;
}

bool insidePolygon(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& q) {
  bool in = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
    if ((poly[i].y() > q.y()) != (poly[j].y() > q.y()) &&
        q.x() < poly[j].x() + (q.y() - poly[j].y()) / (poly[i].y() - poly[j].y()) * (poly[i].x() - poly[j].x()))
      in = !in;
  return in;
}

constexpr ImU32 kSheetColor = IM_COL32(38, 41, 48, 255);
constexpr ImU32 kSheetBorder = IM_COL32(70, 75, 86, 255);
constexpr ImU32 kCutColor = IM_COL32(150, 156, 170, 255);
constexpr ImU32 kSewColor = IM_COL32(40, 44, 54, 255);
constexpr ImU32 kFlagColor = IM_COL32(230, 45, 45, 255);
constexpr ImU32 kHoverColor = IM_COL32(255, 255, 255, 255);
constexpr ImU32 kInkColor = IM_COL32(28, 30, 36, 255); // grain arrow and labels, on the piece's fill

} // namespace

bool PatternView::designChanged(const AppState& app) const {
  if (!app.design) return madeFor_ != nullptr || fieldFor_.size() != 0;
  const DesignView& d = *app.design;
  return d.workspace.get() != madeFor_ || d.field.size() != fieldFor_.size() || d.field != fieldFor_;
}

void PatternView::request(AppState& app) {
  pattern.reset();
  vertexPanel_.clear();
  error.clear();
  inside_.clear();
  pieceRects.clear();
  hoveredPiece = -1;
  bodyPanel_ = -1;
  if (!app.design) {
    madeFor_ = nullptr;
    fieldFor_.resize(0);
    app.jobs().cancel("pattern-view");
    return;
  }
  madeFor_ = app.design->workspace.get();
  fieldFor_ = app.design->field;
  const std::uint64_t id = ++request_;
  auto ws = app.design->workspace;
  auto design = std::make_shared<const Design>(app.design->design);
  auto field = std::make_shared<const DesignField>(app.design->field);
  auto panels = std::make_shared<const PanelSet>(app.design->panels);
  app.jobs().submit(
      "pattern-view", "pattern view",
      [this, ws, design, field, panels, id]() -> JobScheduler::Work {
        return [this, ws, design, field, panels, id](const CancelToken&) -> JobScheduler::Apply {
          auto result = std::make_shared<PatternJobResult>();
          try {
            const GarmentDomain* domain = ws->domain();
            if (!domain) throw Error("the body has no garment domain");
            const BodyMeasurements size = ws->measured() ? *ws->measured() : presetMeasurements(BodyPreset::Male);
            result->pattern = std::make_shared<const Pattern>(
                makePattern({domain, design.get(), field.get(), measurementsLabel(size)}));
            result->vertexPanel = spreadPanelLabels(ws->surface(), panels->vertexPanel);
          } catch (const std::exception& e) {
            result->error = e.what();
          }
          return [this, result, id] {
            if (id != request_) return; // a newer design was opened meanwhile
            pattern = result->pattern;
            vertexPanel_ = result->vertexPanel;
            error = result->error;
            if (pattern) {
              int flagged = 0;
              for (const PatternPiece& p : pattern->pieces) flagged += p.distortion.flagged;
              std::printf("pattern view: %zu pieces, %d flagged, marker %.1f cm\n", pattern->pieces.size(), flagged,
                          pattern->layout.length);
              std::fflush(stdout);
            }
          };
        };
      },
      JobScheduler::Running::Cancel);
}

void PatternView::close(AppState& app, ViewSettings& view) {
  open = false;
  app.jobs().cancel("pattern-view");
  ++request_;
  pattern.reset();
  vertexPanel_.clear();
  madeFor_ = nullptr;
  fieldFor_.resize(0);
  hoveredPiece = bodyPanel_ = -1;
  if (view.highlightPanel >= 0) {
    view.highlightPanel = -1;
    app.dirty.colors = true;
  }
}

void PatternView::hoverBody(const AppState& app, int face) {
  bodyPanel_ = -1;
  if (face < 0 || !app.design || app.design->workspace.get() != madeFor_ || vertexPanel_.empty()) return;
  const Eigen::MatrixX3i& faces = app.design->workspace->surface().faces();
  if (face >= faces.rows()) return;
  for (int k = 0; k < 3 && bodyPanel_ < 0; ++k) {
    const int v = faces(face, k);
    if (v >= 0 && v < static_cast<int>(vertexPanel_.size())) bodyPanel_ = vertexPanel_[static_cast<size_t>(v)];
  }
}

std::optional<ImVec2> PatternView::pointInPiece(int i) const {
  if (i < 0 || i >= static_cast<int>(inside_.size())) return std::nullopt;
  return inside_[static_cast<size_t>(i)];
}

void PatternView::draw(AppState& app, ViewSettings& view, float left, float top, float w, float h) {
  if (designChanged(app)) request(app);
  ImGui::SetNextWindowPos(ImVec2(left, top));
  ImGui::SetNextWindowSize(ImVec2(w, h));
  ImGui::SetNextWindowBgAlpha(0.95f);
  bool keep = true;
  ImGui::Begin("Pattern", &keep,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoScrollbar |
                   ImGuiWindowFlags_NoScrollWithMouse);
  int hovered = -1;
  if (!pattern) {
    pieceRects.clear();
    inside_.clear();
    canvas = ImVec4(0, 0, 0, 0);
    if (!app.design)
      ImGui::TextDisabled("Open a design to see its pattern pieces.");
    else if (!error.empty()) {
      ImGui::PushStyleColor(ImGuiCol_Text, kErrorTextColor);
      ImGui::TextWrapped("No pattern: %s", error.c_str());
      ImGui::PopStyleColor();
    } else
      ImGui::TextColored(kBusyTextColor, "Flattening the panels ...");
  } else {
    const Pattern& pat = *pattern;
    int flagged = 0;
    for (const PatternPiece& p : pat.pieces) flagged += p.distortion.flagged;
    double area2d = 0.0;
    for (const PatternPiece& p : pat.pieces) area2d += p.area2d;
    ImGui::Text("%zu pieces, %d flagged; marker %.0f cm on %.0f cm, %.0f %% used", pat.pieces.size(), flagged,
                pat.layout.length, pat.layout.sheetWidth, 100.0 * pat.layout.utilisation);
    ImGui::Text("pieces' area %+.1f %% of the garment's", 100.0 * (area2d / std::max(1e-9, pat.domainArea) - 1.0));
    ImGui::SameLine();
    const bool fit = ImGui::SmallButton("Fit");
    helpMarker("The pieces as laid on the fabric sheet (grain vertical): panel colour inside the sew line, the cut "
               "line around it (seam allowance), notches, grain arrow. Red sew line: the piece's area is off its 3D "
               "area by more than the bound (hover for the figures). Hover a piece to highlight its panel on the "
               "body, or a panel on the body to find its piece. Wheel: zoom; drag: pan; double click: fit.");
    if (fit) zoom_ = 1.0f, pan_ = ImVec2(0, 0);

    // Canvas and transform: screen = base + scale * (X - lo.x, hi.y - Y) (sheet y up, screen y down).
    const ImVec2 c0 = ImGui::GetCursorScreenPos();
    const ImVec2 size = ImGui::GetContentRegionAvail();
    const ImVec2 c1(c0.x + std::max(size.x, 10.0f), c0.y + std::max(size.y, 10.0f));
    canvas = ImVec4(c0.x, c0.y, c1.x, c1.y);
    ImGui::InvisibleButton("##canvas", ImVec2(c1.x - c0.x, c1.y - c0.y),
                           ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonMiddle);
    const bool canvasHovered = ImGui::IsItemHovered();
    Eigen::Vector2d lo(0.0, 0.0), hi(pat.layout.sheetWidth, pat.layout.length);
    for (const PatternPiece& p : pat.pieces)
      for (const auto& q : p.cutLine) {
        lo = lo.cwiseMin(q + p.offset);
        hi = hi.cwiseMax(q + p.offset);
      }
    const float margin = 8.0f;
    const float fitScale = std::min((c1.x - c0.x - 2 * margin) / float(std::max(1e-6, hi.x() - lo.x())),
                                    (c1.y - c0.y - 2 * margin) / float(std::max(1e-6, hi.y() - lo.y())));
    ImGuiIO& io = ImGui::GetIO();
    const ImVec2 centre(0.5f * (c0.x + c1.x), 0.5f * (c0.y + c1.y));
    auto baseFor = [&](float scale) {
      return ImVec2(centre.x - 0.5f * scale * float(hi.x() - lo.x()) + pan_.x,
                    centre.y - 0.5f * scale * float(hi.y() - lo.y()) + pan_.y);
    };
    if (canvasHovered && io.MouseWheel != 0.0f) {
      // Zoom about the mouse: the sheet point under it stays.
      const float s0 = fitScale * zoom_;
      const ImVec2 b0 = baseFor(s0);
      const ImVec2 rel((io.MousePos.x - b0.x) / s0, (io.MousePos.y - b0.y) / s0);
      zoom_ = std::clamp(zoom_ * std::pow(1.15f, io.MouseWheel), 0.5f, 40.0f);
      const float s1 = fitScale * zoom_;
      const ImVec2 b1 = baseFor(s1);
      pan_.x += io.MousePos.x - (b1.x + s1 * rel.x);
      pan_.y += io.MousePos.y - (b1.y + s1 * rel.y);
    }
    if (ImGui::IsItemActive() && (ImGui::IsMouseDragging(ImGuiMouseButton_Left, 2.0f) ||
                                  ImGui::IsMouseDragging(ImGuiMouseButton_Middle, 2.0f))) {
      pan_.x += io.MouseDelta.x;
      pan_.y += io.MouseDelta.y;
      dragging_ = true;
    } else if (!ImGui::IsItemActive()) {
      dragging_ = false;
    }
    if (canvasHovered && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) zoom_ = 1.0f, pan_ = ImVec2(0, 0);
    const float scale = fitScale * zoom_;
    const ImVec2 base = baseFor(scale);
    auto toScreen = [&](const Eigen::Vector2d& sheet) {
      return ImVec2(base.x + scale * float(sheet.x() - lo.x()), base.y + scale * float(hi.y() - sheet.y()));
    };
    auto toSheet = [&](const ImVec2& s) {
      return Eigen::Vector2d(lo.x() + (s.x - base.x) / scale, hi.y() - (s.y - base.y) / scale);
    };

    // The piece under the mouse here, else the piece of the panel under the mouse on the body.
    if (canvasHovered && !dragging_) {
      const Eigen::Vector2d m = toSheet(io.MousePos);
      for (int i = 0; i < static_cast<int>(pat.pieces.size()) && hovered < 0; ++i)
        if (insidePolygon(pat.pieces[static_cast<size_t>(i)].cutLine, m - pat.pieces[static_cast<size_t>(i)].offset))
          hovered = i;
    }
    const bool fromBody = hovered < 0 && bodyPanel_ >= 0;
    if (fromBody)
      for (int i = 0; i < static_cast<int>(pat.pieces.size()); ++i)
        if (pat.pieces[static_cast<size_t>(i)].panel == bodyPanel_) hovered = i;

    ImDrawList* dl = ImGui::GetWindowDrawList();
    dl->PushClipRect(c0, c1, true);
    dl->AddRectFilled(toScreen({lo.x(), hi.y()}), toScreen({hi.x(), lo.y()}), kSheetColor);
    dl->AddRect(toScreen({0.0, pat.layout.length}), toScreen({pat.layout.sheetWidth, 0.0}), kSheetBorder);
    const ImVec2 white = ImGui::GetFontTexUvWhitePixel();
    pieceRects.assign(pat.pieces.size(), ImVec4(0, 0, 0, 0));
    inside_.assign(pat.pieces.size(), ImVec2(0, 0));
    for (size_t i = 0; i < pat.pieces.size(); ++i) {
      const PatternPiece& p = pat.pieces[i];
      const bool isHovered = static_cast<int>(i) == hovered;
      glm::vec4 fill = render::panelColor(p.panel);
      if (isHovered) fill = mix(fill, glm::vec4(1.0f), 0.45f);
      const ImU32 fillColor = toImU32(fill);
      // The flattened panel mesh, triangle by triangle (no anti-aliased fringes between neighbours).
      const int nv = static_cast<int>(p.meshUv.rows()), nf = static_cast<int>(p.meshFaces.rows());
      std::vector<ImVec2> screen(static_cast<size_t>(nv));
      for (int v = 0; v < nv; ++v) screen[static_cast<size_t>(v)] = toScreen(p.meshUv.row(v).transpose() + p.offset);
      double largest = -1.0;
      constexpr int kBatch = 8000; // triangles per reservation: 3 vertices each, well inside 16-bit indices
      for (int f0 = 0; f0 < nf; f0 += kBatch) {
        const int count = std::min(kBatch, nf - f0);
        dl->PrimReserve(3 * count, 3 * count);
        for (int f = f0; f < f0 + count; ++f) {
          const ImVec2 &a = screen[static_cast<size_t>(p.meshFaces(f, 0))],
                       &b = screen[static_cast<size_t>(p.meshFaces(f, 1))],
                       &c = screen[static_cast<size_t>(p.meshFaces(f, 2))];
          const ImDrawIdx idx = static_cast<ImDrawIdx>(dl->_VtxCurrentIdx);
          dl->PrimWriteVtx(a, white, fillColor);
          dl->PrimWriteVtx(b, white, fillColor);
          dl->PrimWriteVtx(c, white, fillColor);
          dl->PrimWriteIdx(idx);
          dl->PrimWriteIdx(static_cast<ImDrawIdx>(idx + 1));
          dl->PrimWriteIdx(static_cast<ImDrawIdx>(idx + 2));
          const double area = std::abs((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
          if (area > largest) {
            largest = area;
            inside_[i] = ImVec2((a.x + b.x + c.x) / 3.0f, (a.y + b.y + c.y) / 3.0f);
          }
        }
      }
      // Cut line, sew line (red when flagged), notches.
      std::vector<ImVec2> cut, sew;
      ImVec2 rlo(1e30f, 1e30f), rhi(-1e30f, -1e30f);
      for (const auto& q : p.cutLine) {
        cut.push_back(toScreen(q + p.offset));
        rlo = ImVec2(std::min(rlo.x, cut.back().x), std::min(rlo.y, cut.back().y));
        rhi = ImVec2(std::max(rhi.x, cut.back().x), std::max(rhi.y, cut.back().y));
      }
      pieceRects[i] = ImVec4(rlo.x, rlo.y, rhi.x, rhi.y);
      for (const auto& q : p.sewLine) sew.push_back(toScreen(q + p.offset));
      if (cut.size() >= 2)
        dl->AddPolyline(cut.data(), static_cast<int>(cut.size()), kCutColor, ImDrawFlags_Closed, 1.0f);
      if (sew.size() >= 2)
        dl->AddPolyline(sew.data(), static_cast<int>(sew.size()),
                        isHovered              ? kHoverColor
                        : p.distortion.flagged ? kFlagColor
                                               : kSewColor,
                        ImDrawFlags_Closed, isHovered || p.distortion.flagged ? 2.5f : 1.2f);
      for (const Notch& n : p.notches)
        dl->AddLine(toScreen(n.position + p.offset), toScreen(n.position + n.depth * n.direction + p.offset), kCutColor,
                    1.5f);
      // Grain arrow (up the grain; down on a piece the layout turned).
      const ImVec2 g0 = toScreen(p.grainFrom + p.offset), g1 = toScreen(p.grainTo + p.offset);
      dl->AddLine(g0, g1, kInkColor, 1.5f);
      const Eigen::Vector2d dir = (p.grainTo - p.grainFrom).normalized();
      const Eigen::Vector2d side(-dir.y(), dir.x());
      const double head = std::min(2.0, 0.25 * (p.grainTo - p.grainFrom).norm());
      dl->AddTriangleFilled(g1, toScreen(p.grainTo - head * dir + 0.5 * head * side + p.offset),
                            toScreen(p.grainTo - head * dir - 0.5 * head * side + p.offset), kInkColor);
      // Name, where it fits inside the piece.
      const ImVec2 ts = ImGui::CalcTextSize(p.name.c_str());
      if (ts.x < 0.85f * (rhi.x - rlo.x) && ts.y < 0.5f * (rhi.y - rlo.y)) {
        const float x =
            std::clamp(inside_[i].x - 0.5f * ts.x, rlo.x + 4.0f, std::max(rlo.x + 4.0f, rhi.x - ts.x - 4.0f));
        dl->AddText(ImVec2(x, inside_[i].y - 0.5f * ts.y), kInkColor, p.name.c_str());
      }
    }
    dl->PopClipRect();
    if (hovered >= 0 && canvasHovered) {
      const PatternPiece& p = pat.pieces[static_cast<size_t>(hovered)];
      const PanelDistortion& d = p.distortion;
      ImGui::BeginTooltip();
      ImGui::Text("%s  (panel %d, %s)", p.name.c_str(), p.panel, p.quantity.c_str());
      ImGui::Text("area 3D %.0f cm2 -> 2D %.0f cm2", p.area3d, p.area2d);
      if (d.flagged) ImGui::PushStyleColor(ImGuiCol_Text, kErrorTextColor);
      ImGui::Text("area error %+.2f %% (bound %.0f %%)", 100.0 * (d.areaRatio - 1.0),
                  100.0 * pat.options.flatten.areaDistortionBound);
      if (d.flagged) ImGui::PopStyleColor();
      ImGui::Text("stretch max %.3f, p95 %.3f; %zu edges, %zu notches", d.maxStretch, d.p95Stretch, p.edges.size(),
                  p.notches.size());
      if (!d.flagReason.empty()) {
        ImGui::PushTextWrapPos(ImGui::GetFontSize() * 28.0f);
        ImGui::TextDisabled("%s", d.flagReason.c_str());
        ImGui::PopTextWrapPos();
      }
      ImGui::EndTooltip();
    }
  }
  ImGui::End();
  if (!keep) {
    close(app, view);
    return;
  }
  hoveredPiece = hovered;
  const int panel = pattern && hovered >= 0 ? pattern->pieces[static_cast<size_t>(hovered)].panel : -1;
  if (panel != view.highlightPanel) {
    view.highlightPanel = panel;
    app.dirty.colors = true;
  }
}

} // namespace stylevo::gui
