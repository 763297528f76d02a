#pragma once
// The Anatomy panel of a loaded body: its landmarks, each with where it came from (detected, placed by hand, missing
// with the reason detection gave, implausible with the plausibility check's fault) and the check's confidence
// (core/anatomy/landmark_check.h); placing one by hand (choose it, then click the body: picked like a stroke);
// "Detect again" (keeps the placed ones, detects the rest); the landmarks JSON (save, load). As soon as every
// landmark is usable the body is rebuilt with them — regions, sagittal plane, trunk line, D_s, mirror map, domain —
// through AppState::startWorkspace, in the "body" lane like any other body (the UI thread never waits), and the
// default streamlines and design follow on the new domain.
//
// The placed landmarks live in AppState::bodySource.placedLandmarks (body coordinates, projected onto the body when
// it is built); the workspace's LandmarkSearch says what detection made of the rest.
#include "app/gui/app_state.h"
#include "core/mesh/bvh.h"
#include "render/surface_paint.h"

#include <Eigen/Core>
#include <imgui.h>
#include <string>
#include <vector>

namespace stylevo::gui {

struct AnatomyPanel {
  explicit AnatomyPanel(const AppOptions& options);
  // The "Anatomy" section of the side panel (only for a body loaded from a file); open on its own while the body
  // has no anatomy.
  void drawSection(AppState& app);
  void draw(AppState& app);
  // The viewport was clicked on the body at `hit`: places the chosen landmark there. False when none is chosen.
  bool place(AppState& app, const RayHit& hit);

  int placing = -1;                     // landmarkNames() index the next click on the body places; -1: none
  std::vector<ImVec4> placeButtons;     // screen rectangles of the rows' Place buttons, landmarkNames() order
  ImVec4 detectAgainButton{0, 0, 0, 0}; // screen rectangle of "Detect again" (zero while the panel is not drawn)
  char path[512] = "landmarks.json";
  bool opened = false; // the section was opened for a body without anatomy
  int reveal = -1;     // scroll the side panel to this row on the next draw (-1: none)
};

// Actions (also for the screenshot harness). placeLandmark rebuilds the body once every landmark is usable.
void placeLandmark(AppState& app, const std::string& name, const Eigen::Vector3d& position);
void detectLandmarksAgain(AppState& app);                   // drops nothing placed; detects the rest
bool loadLandmarks(AppState& app, const std::string& path); // its landmarks become placed ones; false + message
bool saveLandmarks(AppState& app, const std::string& path); // the usable and placed ones, atomically; false + message

// What a landmark's row and marker show.
struct LandmarkView {
  std::string name;
  LandmarkSource source = LandmarkSource::Missing;
  bool placed = false;  // placed by hand (in bodySource), possibly not yet in the workspace's search
  bool pending = false; // placed since the workspace was built (checked when it is rebuilt)
  std::optional<Eigen::Vector3d> position;
  std::string fault;
  double confidence = 0.0;
};
// One per landmark (landmarkNames() order) for a file body's workspace; empty for other bodies.
std::vector<LandmarkView> landmarkViews(const AppState& app);
// A marker per landmark with a position: a three-axis star `size` cm across, coloured by its status (detected
// green, placed blue, implausible red). Shown while the body has no anatomy or has landmarks placed by hand.
std::vector<render::Polyline> landmarkMarkers(const AppState& app, double size = 3.0);

} // namespace stylevo::gui
