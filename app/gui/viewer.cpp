#include "app/gui/viewer.h"

#include "core/design/curves_to_field.h"
#include "core/design/design_io.h"
#include "core/design/exemplars.h"
#include "core/geodesic/heat_geodesics.h"
#include "core/streamlines/streamline_tracer.h"
#include "core/util/error.h"
#include "render/body_geometry.h"
#include "render/gl.h"
#include "render/offscreen_target.h"

#include <GLFW/glfw3.h>
#include <algorithm>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <cmath>
#include <filesystem>
#include <imgui.h>
#include <iostream>
#include <stb/stb_image_write.h>
#include <thread>

namespace stylevo::gui {

namespace fs = std::filesystem;

namespace {

constexpr glm::vec4 kStrokeColor{1.00f, 0.48f, 0.05f, 1.0f};
constexpr glm::vec4 kSelectedStrokeColor{1.00f, 0.90f, 0.15f, 1.0f};
constexpr glm::vec4 kSketchColor{1.00f, 0.75f, 0.30f, 0.9f};
constexpr glm::vec4 kStreamlineColor{0.16f, 0.20f, 0.30f, 1.0f};
constexpr glm::vec4 kCurveColor{0.80f, 0.05f, 0.16f, 1.0f};
constexpr glm::vec4 kBoundaryColor{0.96f, 0.97f, 1.00f, 0.95f};
constexpr glm::vec4 kCrossColor{0.12f, 0.16f, 0.26f, 0.55f};
constexpr glm::vec4 kBandColor{0.30f, 0.31f, 0.34f, 1.0f};

template <class T>
bool ready(const std::future<T>& f) {
  return f.valid() && f.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
}

glm::vec3 toGlm(const Eigen::Vector3d& v) {
  return glm::vec3(float(v.x()), float(v.y()), float(v.z()));
}

// Boundary loops of a surface (connectivity from `s`, positions from `pose`) as lifted 3D polylines (one
// polyline per boundary edge).
std::vector<render::Polyline> boundaryLines(const Body& s, const render::MeshPose& pose, float lift,
                                            const glm::vec4& color, float width) {
  std::vector<render::Polyline> out;
  const auto& adj = s.faceAdjacency();
  for (int f = 0; f < s.numFaces() && f < pose.numFaces(); ++f) {
    for (int k = 0; k < 3; ++k) {
      if (adj(f, k) >= 0) continue;
      const Eigen::Vector3d n = pose.faceNormals.row(f).transpose() * lift;
      render::Polyline p{{toGlm(pose.corner(f, k) + n), toGlm(pose.corner(f, (k + 1) % 3) + n)}, color, width};
      out.push_back(std::move(p));
    }
  }
  return out;
}

// Panel label per vertex with the band (label -1) filled from the nearest labelled vertex (breadth-first over
// edges), so panel colours meet under the curve instead of fading through a grey band.
std::vector<int> spreadPanelLabels(const Body& s, const Eigen::VectorXi& labels) {
  const int n = s.numVertices();
  std::vector<int> out(static_cast<size_t>(n), -1);
  std::vector<std::vector<int>> nbr(static_cast<size_t>(n));
  for (int f = 0; f < s.numFaces(); ++f)
    for (int k = 0; k < 3; ++k)
      nbr[s.faces()(f, k)].push_back(s.faces()(f, (k + 1) % 3)),
          nbr[s.faces()(f, (k + 1) % 3)].push_back(s.faces()(f, k));
  std::vector<int> queue;
  for (int v = 0; v < n && v < labels.size(); ++v)
    if (labels(v) >= 0) out[v] = labels(v), queue.push_back(v);
  for (size_t head = 0; head < queue.size(); ++head)
    for (int w : nbr[queue[head]])
      if (out[w] < 0) out[w] = out[queue[head]], queue.push_back(w);
  return out;
}

// Field (from the design, or computed from its curves) and panels of a design on the workspace surface.
DesignView finishDesign(std::shared_ptr<const Workspace> ws, Design design, const std::string& label) {
  DesignView view;
  view.workspace = ws;
  view.path = label;
  view.design = std::move(design);
  const Body& surface = ws->surface();
  if (view.design.field && view.design.field->size() == surface.numVertices()) {
    view.field = *view.design.field;
  } else {
    if (view.design.curves.empty()) throw InputError(label, "the design has no curves and no field");
    HeatGeodesicSolver heat(surface);
    view.field = curvesToField(heat, view.design.curves);
  }
  view.panels = computePanels(surface, view.field);
  return view;
}

DesignView prepareDesign(std::shared_ptr<const Workspace> ws, const std::string& path) {
  DesignView view = finishDesign(ws, readDesign(path, ws->surface()), path);
  return view;
}

// An exemplar recipe on this body: the stored assets/designs/<name>.json when it fits the surface, else built
// from the domain's anatomy.
DesignView prepareExemplar(std::shared_ptr<const Workspace> ws, const std::string& name) {
  if (!ws->domain()) throw Error("exemplar " + name + ": needs a garment domain (" + ws->domainError() + ")");
  const fs::path stored = fs::path(STYLEVO_ASSET_DIR) / "designs" / (name + ".json");
  std::error_code ec;
  if (fs::is_regular_file(stored, ec)) {
    try {
      DesignView view = finishDesign(ws, readDesign(stored.string(), ws->surface()),
                                     "exemplar " + name + " (" + stored.string() + ")");
      view.exemplar = name;
      return view;
    } catch (const InputError&) {
      // another body: build the recipe on this one
    }
  }
  Design design = makeExemplar(*ws->domain(), name);
  if (design.name.empty()) design.name = name;
  DesignView view = finishDesign(ws, std::move(design), "exemplar " + name);
  view.exemplar = name;
  return view;
}

FieldResult solveField(std::shared_ptr<const Workspace> ws, StrokeSet strokes, std::uint64_t revision,
                       TraceOptions trace) {
  const auto t0 = std::chrono::steady_clock::now();
  FieldResult r;
  r.workspace = ws;
  r.revision = revision;
  r.field = ws->fieldSolver().solve(strokes);
  if (!strokes.strokes.empty()) r.streamlines = traceStreamlines(ws->surface(), r.field, trace);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

// The template's positions for `m` (warm-started from `start`) and the display of `ws` posed on them.
PreviewResult previewBody(std::shared_ptr<const Workspace> ws, BodyMeasurements m, BodyFitState start) {
  const auto t0 = std::chrono::steady_clock::now();
  PreviewResult r;
  r.workspace = ws;
  r.requested = m;
  r.preview = BodyGenerator::shared().preview(m, start.valid ? &start : nullptr);
  if (ws && ws->source().kind == BodySource::Kind::Generated &&
      ws->body().numVertices() == static_cast<int>(r.preview.positions.rows()))
    r.pose = poseDisplayMesh(*ws, r.preview.positions);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

// The open design moved to a rebuilt body of the same connectivity: the same curves (face + barycentric
// coordinates), their field and panels recomputed on the new surface.
DesignView carryDesign(std::shared_ptr<const Workspace> ws, Design design, std::string label, std::string exemplar) {
  if (!design.curves.empty()) design.field.reset();
  DesignView view = finishDesign(ws, std::move(design), label);
  view.exemplar = std::move(exemplar);
  return view;
}

bool sameMeasurements(const BodyMeasurements& a, const BodyMeasurements& b) {
  return a.preset == b.preset && a.height == b.height && a.chest == b.chest && a.waist == b.waist && a.hip == b.hip &&
         a.thigh == b.thigh && a.neck == b.neck && a.shoulderWidth == b.shoulderWidth && a.armLength == b.armLength &&
         a.inseam == b.inseam;
}

void applyStyle() {
  ImGui::StyleColorsDark();
  ImGuiStyle& s = ImGui::GetStyle();
  s.WindowRounding = 0.0f;
  s.FrameRounding = 4.0f;
  s.GrabRounding = 4.0f;
  s.FramePadding = ImVec2(8, 4);
  s.ItemSpacing = ImVec2(8, 6);
  s.WindowPadding = ImVec2(12, 10);
  s.WindowBorderSize = 0.0f;
  ImVec4* c = s.Colors;
  c[ImGuiCol_WindowBg] = ImVec4(0.105f, 0.11f, 0.125f, 1.0f);
  c[ImGuiCol_Header] = ImVec4(0.20f, 0.24f, 0.30f, 1.0f);
  c[ImGuiCol_HeaderHovered] = ImVec4(0.26f, 0.32f, 0.40f, 1.0f);
  c[ImGuiCol_HeaderActive] = ImVec4(0.30f, 0.38f, 0.48f, 1.0f);
  c[ImGuiCol_FrameBg] = ImVec4(0.17f, 0.18f, 0.21f, 1.0f);
  c[ImGuiCol_FrameBgHovered] = ImVec4(0.22f, 0.24f, 0.28f, 1.0f);
  c[ImGuiCol_Button] = ImVec4(0.20f, 0.25f, 0.32f, 1.0f);
  c[ImGuiCol_ButtonHovered] = ImVec4(0.27f, 0.34f, 0.44f, 1.0f);
  c[ImGuiCol_ButtonActive] = ImVec4(0.32f, 0.41f, 0.53f, 1.0f);
  c[ImGuiCol_CheckMark] = ImVec4(1.00f, 0.58f, 0.15f, 1.0f);
  c[ImGuiCol_SliderGrab] = ImVec4(1.00f, 0.58f, 0.15f, 0.85f);
  c[ImGuiCol_SliderGrabActive] = ImVec4(1.00f, 0.66f, 0.25f, 1.0f);
  c[ImGuiCol_PlotHistogram] = ImVec4(0.95f, 0.52f, 0.14f, 1.0f);
  c[ImGuiCol_Separator] = ImVec4(0.25f, 0.27f, 0.31f, 1.0f);
}

const GarmentKind kGarmentKinds[] = {GarmentKind::FullSuit, GarmentKind::Shorty, GarmentKind::RashGuard,
                                     GarmentKind::Leggings};

} // namespace

Viewer::Viewer(AppOptions options) : options_(std::move(options)) {
  coloring_ = options_.coloring;
  renderOptions_.wireframe = options_.wireframe;
  showCrosses_ = options_.crosses;
  camera_.setView(options_.view);
  for (int i = 0; i < 4; ++i)
    if (garmentKindName(kGarmentKinds[i]) == options_.garment) garmentIndex_ = i;
  presetIndex_ = options_.preset == "female" ? 0 : 1;
  for (size_t i = 0; i < exemplarCatalogue().size(); ++i)
    if (exemplarCatalogue()[i].name == options_.exemplar) exemplarIndex_ = static_cast<int>(i);
  std::snprintf(bodyPathBuf_, sizeof(bodyPathBuf_), "%s", options_.bodyPath.c_str());
  std::snprintf(strokesPathBuf_, sizeof(strokesPathBuf_), "%s",
                options_.streamlinesPath.empty() ? "strokes.json" : options_.streamlinesPath.c_str());
  std::snprintf(designPathBuf_, sizeof(designPathBuf_), "%s", options_.designPath.c_str());
}

Viewer::~Viewer() {
  // Jobs hold only shared workspaces and copies, so letting them finish is safe; wait so nothing outlives us.
  if (workspaceJob_.valid()) workspaceJob_.wait();
  if (fieldJob_.valid()) fieldJob_.wait();
  if (designJob_.valid()) designJob_.wait();
  if (previewJob_.valid()) previewJob_.wait();
  renderer_.reset();
  if (imguiReady_) {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }
  if (window_) glfwDestroyWindow(window_);
  glfwTerminate();
}

void Viewer::createWindow(bool visible) {
  glfwSetErrorCallback([](int code, const char* text) { std::cerr << "glfw error " << code << ": " << text << "\n"; });
  if (!glfwInit()) throw Error("glfw: cannot initialise (no display? run under xvfb-run for headless use)");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GL_TRUE);
  glfwWindowHint(GLFW_SAMPLES, 4);
  glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
  window_ = glfwCreateWindow(options_.width, options_.height, "stylevo", nullptr, nullptr);
  if (!window_) throw Error("glfw: cannot create an OpenGL 3.3 core window");
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(1);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;
  applyStyle();
  // A proportional font when the system has one; ImGui's built-in bitmap font otherwise.
  for (const char* font :
       {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", "/usr/share/fonts/truetype/noto/NotoSans-Regular.ttf"}) {
    std::error_code ec;
    if (fs::is_regular_file(font, ec) && ImGui::GetIO().Fonts->AddFontFromFileTTF(font, 15.0f)) break;
  }
  ImGui_ImplGlfw_InitForOpenGL(window_, true);
  ImGui_ImplOpenGL3_Init("#version 330");
  imguiReady_ = true;
  renderer_ = std::make_unique<render::SceneRenderer>();
}

void Viewer::message(const std::string& text, bool error) {
  message_ = text;
  messageIsError_ = error;
  messageTime_ = std::chrono::steady_clock::now();
  (error ? std::cerr : std::cout) << (error ? "error: " : "") << text << "\n";
}

void Viewer::startWorkspace(const BodySource& source) {
  if (workspaceJob_.valid()) {
    message("a body is still being built; wait for it first", true);
    return;
  }
  bodySource_ = source;
  workspaceStatus_ = source.kind == BodySource::Kind::File ? "Loading " + source.path + " ..." : "Generating body ...";
  workspaceJob_ =
      std::async(std::launch::async, [source, previous = workspace_] { return Workspace::build(source, previous); });
}

void Viewer::onWorkspaceReady(std::shared_ptr<const Workspace> ws) {
  // Strokes and designs carry over only to a surface with the same connectivity.
  const bool sameSurface =
      workspace_ && workspace_->surface().fingerprint().sameConnectivity(ws->surface().fingerprint());
  // A generated body rebuilt at other measurements keeps the camera where the designer left it.
  const bool resized = sameSurface && workspace_->source().kind == BodySource::Kind::Generated &&
                       ws->source().kind == BodySource::Kind::Generated;
  workspace_ = std::move(ws);
  displayMesh_ = buildDisplayMesh(*workspace_);
  workspaceSurface_ = render::meshPose(workspace_->surface());
  if (!lastFit_.valid && workspace_->fit().valid) lastFit_ = workspace_->fit();
  // A preview newer than this body (the sliders moved on while it was built) stays shown, posed on the new body.
  if (shownPreview_) {
    const bool newer = liveMeasurements() &&
                       !sameMeasurements(shownPreview_->requested, workspace_->source().measurements) &&
                       !sameMeasurements(bodySource_.measurements, workspace_->source().measurements) &&
                       shownPreview_->preview.positions.rows() == workspace_->body().numVertices();
    if (newer) {
      shownPreview_->workspace = workspace_;
      shownPreview_->pose = poseDisplayMesh(*workspace_, shownPreview_->preview.positions);
    } else {
      shownPreview_.reset();
    }
  }
  if (liveMeasurements() && !sameMeasurements(bodySource_.measurements, shownRequest())) previewWanted_ = true;
  if (!sameSurface) {
    strokes_.reset();
    field_.reset();
    design_.reset();
    fitness_.reset();
    designCarryWanted_ = false;
  } else {
    // Strokes stay as they are (barycentric on the same faces); the old streamlines stay shown until the field
    // is solved again on the new body; the design's curves move over and get their field and panels there.
    designCarryWanted_ = design_.has_value();
  }
  keepCamera_ = resized;
  surfaceDirty_ = colorsDirty_ = overlaysDirty_ = true;
  requestField();
  if (!workspace_->domainError().empty() && workspace_->source().kind != BodySource::Kind::Sphere)
    message("no garment domain: " + workspace_->domainError(), true);
  else {
    std::string t;
    for (const std::string& s : workspace_->timings()) t += (t.empty() ? "" : ", ") + s;
    message("body ready: " + workspace_->description() + " (" + t + ")", false);
  }
}

void Viewer::requestField() {
  fieldWanted_ = true;
}

bool Viewer::liveMeasurements() const {
  return workspace_ && workspace_->source().kind == BodySource::Kind::Generated;
}

const BodyMeasurements& Viewer::shownRequest() const {
  return shownPreview_ ? shownPreview_->requested : workspace_->source().measurements;
}

const render::MeshPose& Viewer::shownSurface() const {
  return shownPreview_ && shownPreview_->pose ? shownPreview_->pose->surface : workspaceSurface_;
}

const BodyMeasurements* Viewer::shownMeasured() const {
  if (shownPreview_) return &shownPreview_->preview.measured;
  if (workspace_ && workspace_->measured()) return &*workspace_->measured();
  return nullptr;
}

void Viewer::onMeasurementsEdited() {
  try {
    validateMeasurements(bodySource_.measurements);
    measurementError_.clear();
  } catch (const std::exception& e) {
    measurementError_ = e.what();
    return;
  }
  if (liveMeasurements()) previewWanted_ = true;
}

void Viewer::requestRebuild() {
  BodySource src = bodySource_;
  src.kind = BodySource::Kind::Generated;
  src.garment = kGarmentKinds[garmentIndex_];
  src.fit = lastFit_;
  try {
    validateMeasurements(src.measurements);
  } catch (const std::exception& e) {
    message(e.what(), true);
    return;
  }
  if (workspaceJob_.valid())
    pendingSource_ = src; // started when the running build lands (newest wins)
  else
    startWorkspace(src);
}

void Viewer::onPreviewReady(PreviewResult r) {
  lastPreviewSeconds_ = r.seconds;
  if (r.preview.fit.valid) lastFit_ = r.preview.fit;
  if (r.workspace != workspace_ || !r.pose) {
    // The body was replaced while this ran: keep its fit as the next start, preview the sliders on the new body.
    if (liveMeasurements() && !sameMeasurements(bodySource_.measurements, shownRequest())) previewWanted_ = true;
    return;
  }
  if (sameMeasurements(r.requested, workspace_->source().measurements)) {
    // Back at the body's own measurements: show its own positions.
    if (shownPreview_) shownPreview_.reset(), poseDirty_ = true;
    return;
  }
  shownPreview_ = std::move(r);
  poseDirty_ = true;
}

void Viewer::pollJobs(bool wait) {
  if (workspaceJob_.valid() && (wait || ready(workspaceJob_))) {
    try {
      auto ws = workspaceJob_.get();
      onWorkspaceReady(std::move(ws));
    } catch (const std::exception& e) {
      message(e.what(), true);
    }
    workspaceStatus_.clear();
    if (pendingSource_) {
      const BodySource next = *pendingSource_;
      pendingSource_.reset();
      if (!workspace_ || next.kind != workspace_->source().kind || next.garment != workspace_->source().garment ||
          !sameMeasurements(next.measurements, workspace_->source().measurements))
        startWorkspace(next);
    }
  }
  if (fieldJob_.valid() && (wait || ready(fieldJob_))) {
    try {
      FieldResult result = fieldJob_.get();
      if (result.workspace == workspace_) {
        field_ = std::move(result);
        overlaysDirty_ = true;
        evaluateDesignFitness();
      }
    } catch (const std::exception& e) {
      message(std::string("field: ") + e.what(), true);
    }
  }
  if (workspace_ && !workspaceJob_.valid() && !fieldJob_.valid() && fieldWanted_) {
    fieldWanted_ = false;
    fieldJobRevision_ = strokes_.revision();
    fieldJob_ =
        std::async(std::launch::async, solveField, workspace_, strokes_.strokes(), strokes_.revision(), traceOptions_);
    if (wait) pollJobs(true);
  }
  if (designCarryWanted_ && design_ && workspace_ && !workspaceJob_.valid() && !designJob_.valid()) {
    designCarryWanted_ = false;
    designJob_ =
        std::async(std::launch::async, carryDesign, workspace_, design_->design, design_->path, design_->exemplar);
  }
  if (designJob_.valid() && (wait || ready(designJob_))) {
    try {
      DesignView view = designJob_.get();
      if (view.workspace == workspace_) {
        design_ = std::move(view);
        colorsDirty_ = overlaysDirty_ = true;
        evaluateDesignFitness();
        message("design " + design_->path + ": " + std::to_string(design_->design.curves.numCurves()) + " curves, " +
                    std::to_string(design_->panels.count()) + " panels",
                false);
      } else if (!designCarryWanted_) {
        // Opened on a body that was rebuilt meanwhile: with the same connectivity it is shown now and moves to the
        // new body next; otherwise it is dropped. (With a carry wanted, a newer one follows: drop this result.)
        if (!workspace_ ||
            !view.workspace->surface().fingerprint().sameConnectivity(workspace_->surface().fingerprint()))
          throw Error(view.path + ": the body changed while it was opened");
        design_ = std::move(view);
        designCarryWanted_ = true;
        colorsDirty_ = overlaysDirty_ = true;
      }
    } catch (const std::exception& e) {
      message(e.what(), true);
    }
  }
  // Live preview: take a finished one first, so the next request starts from its fit.
  auto landPreview = [this] {
    try {
      onPreviewReady(previewJob_.get());
    } catch (const std::exception& e) {
      message(std::string("preview: ") + e.what(), true);
    }
  };
  if (previewJob_.valid() && (wait || ready(previewJob_))) landPreview();
  if (previewWanted_ && !liveMeasurements()) previewWanted_ = false;
  if (previewWanted_ && !previewJob_.valid() && measurementError_.empty()) {
    previewWanted_ = false;
    previewJob_ = std::async(std::launch::async, previewBody, workspace_, bodySource_.measurements, lastFit_);
    if (wait) landPreview();
  }
}

void Viewer::evaluateDesignFitness() {
  fitness_.reset();
  if (!design_ || !field_ || !workspace_) return;
  try {
    fitness_ = evaluateFitness(workspace_->surface(), field_->field, design_->design.curves.polylines());
  } catch (const std::exception& e) {
    message(std::string("fitness: ") + e.what(), true);
  }
}

void Viewer::openDesign(const std::string& path) {
  if (!workspace_) return;
  if (designJob_.valid()) designJob_.wait();
  designJob_ = std::async(std::launch::async, prepareDesign, workspace_, path);
}

void Viewer::openExemplar(const std::string& name) {
  if (!workspace_) return;
  if (designJob_.valid()) designJob_.wait();
  designJob_ = std::async(std::launch::async, prepareExemplar, workspace_, name);
}

void Viewer::openDefaultDesign() {
  if (!options_.designPath.empty())
    openDesign(options_.designPath);
  else if (options_.defaultDesign && workspace_ && workspace_->domain())
    openExemplar(options_.exemplar);
}

render::Viewport Viewer::viewportRect() const {
  int fbw = 1, fbh = 1, ww = 1, wh = 1;
  glfwGetFramebufferSize(window_, &fbw, &fbh);
  glfwGetWindowSize(window_, &ww, &wh);
  const bool screenshotWithoutUi = !options_.screenshotPath.empty() && !options_.withUi;
  const float scale = ww > 0 ? float(fbw) / float(ww) : 1.0f;
  const int panel = screenshotWithoutUi ? 0 : int(panelWidth_ * scale);
  const int status = screenshotWithoutUi ? 0 : int(26 * scale);
  return render::Viewport{panel, status, std::max(1, fbw - panel), std::max(1, fbh - status)};
}

void Viewer::fitView() {
  if (!renderer_->hasSurface()) return;
  camera_.fit(renderer_->boundsMin(), renderer_->boundsMax(), viewportRect().aspect());
}

void Viewer::syncScene() {
  if (!workspace_) return;
  const Body& surface = workspace_->surface();
  const render::MeshPose& pose = shownSurface();
  const float lift = float(0.08 * surface.meanEdgeLength());
  if (surfaceDirty_) {
    renderer_->setSurface(displayMesh_.geometry);
    renderer_->setSurfaceOcclusion(displayMesh_.occlusion);
    if (!keepCamera_) fitView();
    keepCamera_ = false;
    surfaceDirty_ = false;
    colorsDirty_ = true;
    poseDirty_ = shownPreview_.has_value();
  }
  if (poseDirty_) {
    // Same connectivity: only positions and normals change; colours, scalars and occlusion stay.
    if (shownPreview_ && shownPreview_->pose)
      renderer_->setSurfacePositions(shownPreview_->pose->positions, shownPreview_->pose->normals);
    else
      renderer_->setSurfacePositions(displayMesh_.geometry.positions, displayMesh_.geometry.normals);
    poseDirty_ = false;
    overlaysDirty_ = true;
  }
  if (colorsDirty_) {
    std::vector<glm::vec4> colors;
    Eigen::VectorXd scalars;
    if (design_ && coloring_ == SurfaceColoring::Panels) {
      colors.resize(static_cast<size_t>(surface.numVertices()), kBandColor);
      const std::vector<int> labels = spreadPanelLabels(surface, design_->panels.vertexPanel);
      for (int v = 0; v < surface.numVertices(); ++v)
        if (labels[v] >= 0) colors[v] = render::panelColor(labels[v]);
    } else if (design_ && coloring_ == SurfaceColoring::DesignField) {
      colors.resize(static_cast<size_t>(surface.numVertices()));
      const double dMax = std::max(1e-9, design_->field.maxCoeff());
      const double dMin = std::max(1e-9, -design_->field.minCoeff());
      for (int v = 0; v < surface.numVertices(); ++v) {
        const double d = design_->field(v);
        colors[v] = render::divergingColor(float(d > 0 ? d / dMax : d / dMin));
      }
      scalars = design_->field;
    }
    renderer_->setSurfaceColors(displayCornerColors(displayMesh_, colors));
    renderOptions_.contour = scalars.size() > 0;
    renderer_->setSurfaceScalars(scalars.size() > 0 ? displayScalars(displayMesh_, scalars, 1.0f)
                                                    : std::vector<float>{});
    colorsDirty_ = false;
  }
  if (overlaysDirty_) {
    renderer_->clearLineLayers();
    if (showBoundary_ && workspace_->domain())
      renderer_->setLineLayer("10_boundary", boundaryLines(surface, pose, lift, kBoundaryColor, 2.5f));
    if (showStreamlines_ && field_) {
      std::vector<render::Polyline> lines;
      for (const SurfacePolyline& s : field_->streamlines)
        for (auto& p : render::polylinesOnSurface(pose, s, kStreamlineColor, 1.6f, lift)) lines.push_back(p);
      renderer_->setLineLayer("20_streamlines", lines);
    }
    if (showCrosses_ && field_ && !strokes_.strokes().strokes.empty()) {
      std::vector<render::Polyline> crosses;
      const double h = 0.6 * surface.meanEdgeLength();
      const int step = std::max(1, surface.numFaces() / 3000);
      for (int f = 0; f < surface.numFaces() && f < pose.numFaces(); f += step) {
        if (field_->field.magnitudes(f) < 0.05) continue;
        const Eigen::Vector3d nrm = pose.faceNormals.row(f).transpose();
        const Eigen::Vector3d c = (pose.corner(f, 0) + pose.corner(f, 1) + pose.corner(f, 2)) / 3.0 + nrm * lift;
        // The direction in the (possibly moved) face's plane.
        Eigen::Vector3d d = field_->field.direction(f);
        d -= nrm * nrm.dot(d);
        if (d.norm() < 1e-9) continue;
        d *= h / d.norm();
        const Eigen::Vector3d e = nrm.cross(d);
        crosses.push_back({{toGlm(c - d), toGlm(c + d)}, kCrossColor, 1.2f});
        if (field_->field.symmetry == 4) crosses.push_back({{toGlm(c - e), toGlm(c + e)}, kCrossColor, 1.2f});
      }
      renderer_->setLineLayer("15_crosses", crosses);
    }
    if (showCurves_ && design_) {
      std::vector<render::Polyline> lines;
      for (const Curve& c : design_->design.curves.curves)
        for (auto& p : render::polylinesOnSurface(pose, c.segments, kCurveColor, 5.0f, lift)) lines.push_back(p);
      renderer_->setLineLayer("30_curves", lines);
    }
    if (showStrokes_) {
      std::vector<render::Polyline> lines;
      const auto& set = strokes_.strokes().strokes;
      for (int i = 0; i < static_cast<int>(set.size()); ++i) {
        const bool sel = i == strokes_.selected();
        for (auto& p : render::polylinesOnSurface(pose, set[i].segments, sel ? kSelectedStrokeColor : kStrokeColor,
                                                  sel ? 5.5f : 3.5f, lift * 1.5f))
          lines.push_back(p);
      }
      renderer_->setLineLayer("40_strokes", lines);
    }
    if (!sketchPositions_.empty()) {
      render::Polyline p{{}, kSketchColor, 5.0f};
      for (const Eigen::Vector3d& x : sketchPositions_) p.points.push_back(toGlm(x));
      renderer_->setLineLayer("50_sketch", {p});
    }
    overlaysDirty_ = false;
  }
}

int Viewer::pickStroke(const Eigen::Vector3d& position) const {
  if (!workspace_) return -1;
  const Body& s = workspace_->surface();
  int best = -1;
  double bestDistance = 3.0; // cm
  const auto& set = strokes_.strokes().strokes;
  for (int i = 0; i < static_cast<int>(set.size()); ++i)
    for (const FaceSegment& seg : set[i].segments) {
      const Eigen::Vector3d a = s.position(seg.start()), b = s.position(seg.end());
      const Eigen::Vector3d ab = b - a;
      const double t = ab.squaredNorm() > 0 ? std::clamp((position - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
      const double d = (a + t * ab - position).norm();
      if (d < bestDistance) bestDistance = d, best = i;
    }
  return best;
}

void Viewer::finishSketch() {
  std::vector<SurfacePoint> points;
  points.swap(sketchPoints_);
  sketchPositions_.clear();
  overlaysDirty_ = true;
  if (!workspace_ || points.size() < 2) return;
  try {
    AnchorStroke stroke = strokeFromPoints(workspace_->tracer(), points);
    if (stroke.segments.empty()) return;
    strokes_.add(std::move(stroke));
    requestField();
  } catch (const std::exception& e) {
    message(std::string("stroke: ") + e.what(), true);
  }
}

std::optional<RayHit> Viewer::pickSurface(float px, float py) const {
  if (!workspace_) return std::nullopt;
  const render::Ray r = camera_.ray(px, py, viewportRect());
  return workspace_->surfaceBvh().intersect(Eigen::Vector3d(r.origin.x, r.origin.y, r.origin.z),
                                            Eigen::Vector3d(r.direction.x, r.direction.y, r.direction.z));
}

bool Viewer::sketchAlong(const std::vector<float>& xy) {
  sketchPoints_.clear();
  sketchPositions_.clear();
  // Image pixels (origin top-left) to viewport pixels.
  int fbw = 1, fbh = 1;
  glfwGetFramebufferSize(window_, &fbw, &fbh);
  const render::Viewport vp = viewportRect();
  const float ox = float(vp.x), oy = float(fbh - vp.y - vp.height);
  for (size_t i = 0; i + 3 < xy.size(); i += 2) {
    const float x0 = xy[i] - ox, y0 = xy[i + 1] - oy, x1 = xy[i + 2] - ox, y1 = xy[i + 3] - oy;
    const int steps = std::max(1, int(std::hypot(x1 - x0, y1 - y0) / 4.0f));
    for (int k = (i == 0 ? 0 : 1); k <= steps; ++k) {
      const float t = float(k) / float(steps);
      if (auto hit = pickSurface(x0 + t * (x1 - x0), y0 + t * (y1 - y0))) {
        sketchPoints_.push_back(hit->point);
        sketchPositions_.push_back(hit->position);
      }
    }
  }
  const int before = strokes_.count();
  finishSketch();
  return strokes_.count() > before;
}

void Viewer::handleInput() {
  ImGuiIO& io = ImGui::GetIO();
  const render::Viewport vp = viewportRect();
  int ww = 1, wh = 1, fbw = 1, fbh = 1;
  glfwGetWindowSize(window_, &ww, &wh);
  glfwGetFramebufferSize(window_, &fbw, &fbh);
  const float sx = float(fbw) / float(std::max(1, ww)), sy = float(fbh) / float(std::max(1, wh));
  // Mouse in viewport pixels, origin top-left.
  const float mx = io.MousePos.x * sx - float(vp.x);
  const float my = io.MousePos.y * sy - float(fbh - vp.y - vp.height);
  const bool inside = mx >= 0 && my >= 0 && mx < vp.width && my < vp.height;

  if (!io.WantCaptureKeyboard) {
    if (ImGui::IsKeyPressed(GLFW_KEY_F)) fitView();
    if (ImGui::IsKeyPressed(GLFW_KEY_1)) camera_.setView(render::ViewPreset::Front), fitView();
    if (ImGui::IsKeyPressed(GLFW_KEY_2)) camera_.setView(render::ViewPreset::Back), fitView();
    if (ImGui::IsKeyPressed(GLFW_KEY_3)) camera_.setView(render::ViewPreset::Side), fitView();
    if (ImGui::IsKeyPressed(GLFW_KEY_4)) camera_.setView(render::ViewPreset::Top), fitView();
    if (ImGui::IsKeyPressed(GLFW_KEY_W)) renderOptions_.wireframe = !renderOptions_.wireframe;
    if (ImGui::IsKeyPressed(GLFW_KEY_D)) sketchMode_ = !sketchMode_;
    if (ImGui::IsKeyPressed(GLFW_KEY_DELETE) || ImGui::IsKeyPressed(GLFW_KEY_BACKSPACE)) {
      if (strokes_.selected() >= 0) strokes_.remove(strokes_.selected()), requestField(), overlaysDirty_ = true;
    }
    if (io.KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_Z)) {
      if (io.KeyShift ? strokes_.redo() : strokes_.undo()) requestField(), overlaysDirty_ = true;
    }
    if (io.KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_Y)) {
      if (strokes_.redo()) requestField(), overlaysDirty_ = true;
    }
  }

  auto pick = [&](float px, float py) { return pickSurface(px, py); };

  if (drag_ == Drag::None && inside && !io.WantCaptureMouse) {
    if (io.MouseWheel != 0.0f) camera_.zoom(io.MouseWheel);
    const bool left = ImGui::IsMouseClicked(ImGuiMouseButton_Left);
    const bool right = ImGui::IsMouseClicked(ImGuiMouseButton_Right);
    const bool middle = ImGui::IsMouseClicked(ImGuiMouseButton_Middle);
    if (left || right || middle) {
      pressX_ = lastX_ = mx;
      pressY_ = lastY_ = my;
      if (middle || (left && io.KeyShift))
        drag_ = Drag::Pan;
      else if (right)
        drag_ = Drag::Orbit;
      else if (sketchMode_ && workspace_ && !shownPreview_ && pick(mx, my)) // no drawing on a preview
        drag_ = Drag::Sketch;
      else
        drag_ = Drag::Orbit;
    }
  }
  const float dx = mx - lastX_, dy = my - lastY_;
  switch (drag_) {
  case Drag::Orbit:
    camera_.orbit(dx, dy);
    break;
  case Drag::Pan:
    camera_.pan(dx, dy, float(vp.height));
    break;
  case Drag::Sketch:
    if (sketchPoints_.empty() || std::hypot(dx, dy) >= 3.0f) {
      if (auto hit = pick(mx, my)) {
        const Body& s = workspace_->surface();
        if (sketchPositions_.empty() || (hit->position - sketchPositions_.back()).norm() > 0.25 * s.meanEdgeLength()) {
          sketchPoints_.push_back(hit->point);
          sketchPositions_.push_back(hit->position +
                                     s.faceNormals().row(hit->point.face).transpose() * (0.15 * s.meanEdgeLength()));
          overlaysDirty_ = true;
        }
      }
    } else {
      return; // keep lastX_/lastY_ at the last sample so slow drags still add points
    }
    break;
  case Drag::None:
    break;
  }
  lastX_ = mx;
  lastY_ = my;
  const bool anyDown = io.MouseDown[0] || io.MouseDown[1] || io.MouseDown[2];
  if (drag_ != Drag::None && !anyDown) {
    const bool click = std::hypot(mx - pressX_, my - pressY_) < 3.0f;
    if (drag_ == Drag::Sketch && sketchPoints_.size() >= 2 && !click) {
      finishSketch();
    } else {
      sketchPoints_.clear();
      if (!sketchPositions_.empty()) overlaysDirty_ = true;
      sketchPositions_.clear();
      if (click && inside) {
        if (auto hit = pick(mx, my)) {
          strokes_.select(pickStroke(hit->position));
        } else {
          strokes_.select(-1);
        }
        overlaysDirty_ = true;
      }
    }
    drag_ = Drag::None;
  }
}

void Viewer::frame(bool withUi) {
  syncScene();
  int fbw = 1, fbh = 1;
  glfwGetFramebufferSize(window_, &fbw, &fbh);
  glViewport(0, 0, fbw, fbh);
  glDisable(GL_SCISSOR_TEST);
  glClearColor(0.105f, 0.11f, 0.125f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  renderer_->draw(camera_, viewportRect(), renderOptions_);
  if (withUi) {
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  }
}

int Viewer::run() {
  const bool screenshot = !options_.screenshotPath.empty();
  createWindow(!screenshot);
  BodySource source;
  if (options_.sphere) {
    source.kind = BodySource::Kind::Sphere;
  } else if (!options_.bodyPath.empty()) {
    source.kind = BodySource::Kind::File;
    source.path = options_.bodyPath;
  } else {
    source.kind = BodySource::Kind::Generated;
    source.measurements = presetMeasurements(parsePreset(options_.preset));
  }
  source.garment = parseGarmentKind(options_.garment);
  startWorkspace(source);
  if (screenshot) return runScreenshot();

  bool defaultsApplied = false;
  while (!glfwWindowShouldClose(window_)) {
    // Idle: sleep until input (or a quarter second, to pick up finished jobs); busy: keep drawing.
    const bool busy = workspaceJob_.valid() || fieldJob_.valid() || designJob_.valid() || fieldWanted_ ||
                      previewJob_.valid() || previewWanted_ || pendingSource_ || drag_ != Drag::None;
    if (busy)
      glfwPollEvents();
    else
      glfwWaitEventsTimeout(0.25);
    pollJobs(false);
    if (!defaultsApplied && workspace_) {
      defaultsApplied = true;
      if (!options_.streamlinesPath.empty())
        openStrokes(options_.streamlinesPath);
      else if (options_.defaultStreamlines && workspace_->domain())
        loadDefaultStrokes();
      openDefaultDesign();
      if (!options_.measures.empty() && liveMeasurements()) {
        for (const auto& changes : options_.measures)
          for (const auto& [name, value] : changes) bodySource_.measurements.*measurementMember(name) = value;
        onMeasurementsEdited();
        requestRebuild();
      }
    }
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    handleInput();
    drawUi();
    frame(true);
    glfwSwapBuffers(window_);
  }
  return 0;
}

bool Viewer::applyScreenshotMeasures() {
  if (!liveMeasurements()) {
    std::cerr << "error: --measure: needs a generated body (not --body or --sphere)\n";
    return false;
  }
  fitView(); // frame the default body: the shot then compares with one without --measure
  // Each --measure is one step of a slider drag, a frame apart, through the same non-blocking jobs as the
  // interactive app (newest request wins); with --measure-rebuild each step is also a release.
  auto step = [this] {
    pollJobs(false);
    syncScene();
    std::this_thread::sleep_for(std::chrono::milliseconds(16));
  };
  std::vector<std::string> names;
  for (const auto& changes : options_.measures) {
    for (const auto& [name, value] : changes) {
      bodySource_.measurements.*measurementMember(name) = value;
      if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    }
    onMeasurementsEdited();
    if (!measurementError_.empty()) {
      std::cerr << "error: --measure: " << measurementError_ << "\n";
      return false;
    }
    if (options_.measureRebuild) requestRebuild();
    step();
  }
  auto busy = [this] {
    return workspaceJob_.valid() || pendingSource_ || fieldJob_.valid() || fieldWanted_ || designJob_.valid() ||
           designCarryWanted_ || previewJob_.valid() || previewWanted_;
  };
  const auto start = std::chrono::steady_clock::now();
  while (busy()) {
    if (std::chrono::steady_clock::now() - start > std::chrono::minutes(5)) {
      std::cerr << "error: --measure: the body did not settle within 5 minutes\n";
      return false;
    }
    step();
  }
  const BodyMeasurements* measured = shownMeasured();
  if (!measured) {
    std::cerr << "error: --measure: no measured values for the body shown\n";
    return false;
  }
  const bool rebuilt = sameMeasurements(workspace_->source().measurements, bodySource_.measurements);
  if (options_.measureRebuild && !rebuilt) {
    std::cerr << "error: --measure-rebuild: the body was not rebuilt\n";
    return false;
  }
  std::string line = options_.measureRebuild ? "rebuilt:" : shownPreview_ ? "preview:" : "preview (the body's own):";
  for (const std::string& name : names) {
    char text[128];
    std::snprintf(text, sizeof(text), " %s %.1f (measured %.1f)", name.c_str(),
                  bodySource_.measurements.*measurementMember(name), measured->*measurementMember(name));
    line += text;
  }
  std::cout << line << "; last preview " << lastPreviewSeconds_ << " s; "
            << (options_.measureRebuild ? "kept" : "moved") << " " << strokes_.count() << " strokes, "
            << (field_ ? field_->streamlines.size() : 0) << " streamlines, "
            << (design_ ? design_->design.curves.numCurves() : 0) << " design curves"
            << (design_ ? " (" + design_->path + ")" : std::string()) << "\n";
  return true;
}

int Viewer::runScreenshot() {
  pollJobs(true);
  if (!workspace_) return 1; // message already printed
  if (!options_.streamlinesPath.empty()) {
    if (!openStrokes(options_.streamlinesPath)) return 1;
  } else if (options_.defaultStreamlines && workspace_->domain()) {
    loadDefaultStrokes();
  }
  pollJobs(true);
  openDefaultDesign();
  pollJobs(true);
  if (!options_.designPath.empty() && !design_) return 1;
  camera_.setView(options_.view);
  syncScene();
  fitView();
  for (const std::vector<float>& xy : options_.sketches) {
    if (!sketchAlong(xy)) {
      std::cerr << "error: --sketch: the stroke does not hit the surface\n";
      return 1;
    }
  }
  if (!options_.sketches.empty()) {
    strokes_.select(-1); // a screenshot shows no selection
    std::cout << "sketched " << options_.sketches.size() << " strokes, " << strokes_.count() << " in all\n";
    pollJobs(true);
  }
  if (!options_.measures.empty() && !applyScreenshotMeasures()) return 1;
  render::OffscreenTarget target(options_.width, options_.height, 4);
  for (int i = 0; i < 3; ++i) {
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    if (options_.withUi) drawUi();
    syncScene();
    if (options_.measures.empty()) fitView(); // with --measure: the default body's framing, to compare with it
    target.bind();
    glViewport(0, 0, options_.width, options_.height);
    glClearColor(0.105f, 0.11f, 0.125f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    renderer_->draw(camera_, viewportRect(), renderOptions_);
    ImGui::Render();
    if (options_.withUi) ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    glFinish();
  }
  const std::vector<std::uint8_t> rgba = target.readRgba();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  std::vector<std::uint8_t> rgb(rgba.size() / 4 * 3); // opaque image: drop the blended alpha
  for (size_t i = 0, n = rgba.size() / 4; i < n; ++i)
    for (int c = 0; c < 3; ++c) rgb[3 * i + c] = rgba[4 * i + c];
  if (!stbi_write_png(options_.screenshotPath.c_str(), options_.width, options_.height, 3, rgb.data(),
                      options_.width * 3)) {
    std::cerr << "error: " << options_.screenshotPath << ": cannot write the PNG\n";
    return 1;
  }
  std::cout << "wrote " << options_.screenshotPath << " (" << options_.width << "x" << options_.height << ")\n";
  return 0;
}

} // namespace stylevo::gui
