#pragma once
// Command line of the desktop app.
//   stylevo [--body FILE | --sphere] [--preset male|female] [--garment full_suit|shorty|rash_guard|leggings]
//           [--streamlines FILE] [--design FILE | --exemplar NAME] [--no-default-streamlines] [--no-default-design]
//           [--screenshot OUT.png [--view front|back|side|top] [--size WxH] [--with-ui] [--wireframe] [--crosses]
//            [--color domain|panels|field] [--sketch x,y,x,y,... (repeatable)]
//            [--draw x,y,x,y,... (repeatable) [--draw-empty] [--save-drawn FILE]] [--size-run]
//            [--measure name=value[,name=value...] (repeatable) [--measure-rebuild]]
//            [--click-cell N (repeatable)] [--star N (repeatable)] [--evolve-bench]] [--grid]
//           [--session DIR] [--evolve G [--population N] [--scheme optimal|general] [--threads T]]
//           [--pattern-view [--hover-piece N] [--hover-body X,Y]]
#include "core/anatomy/anatomy.h"
#include "core/anatomy/body_measurements.h"
#include "render/camera.h"

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

namespace stylevo::gui {

enum class SurfaceColoring { Domain, Panels, DesignField };

struct AppOptions {
  std::string bodyPath;        // "" = the default generated body
  bool sphere = false;         // a test sphere instead of a body
  std::string preset = "male"; // generated body preset
  std::string garment = "full_suit";
  std::string streamlinesPath;         // "" = the default streamlines when they exist
  std::string designPath;              // "" = the exemplar below (when the body has a garment domain)
  std::string exemplar = "chest_yoke"; // exemplar recipe shown by default (core/design/exemplars.h)
  bool defaultStreamlines = true;
  bool defaultDesign = true;
  std::string screenshotPath; // non-empty: draw, write the PNG, exit
  render::ViewPreset view = render::ViewPreset::Front;
  int width = 1600, height = 1000;
  bool withUi = false; // screenshot includes the side panel
  bool wireframe = false;
  bool crosses = false; // short field crosses per face
  SurfaceColoring coloring = SurfaceColoring::Panels;
  // Strokes to draw before the screenshot, as if dragged with the mouse: image pixels (origin top-left).
  std::vector<std::vector<float>> sketches;
  // Screenshot: the drawing tool replayed by left clicks in the viewport (image pixels, origin top-left), one --draw
  // per curve (a curve not ended by snapping is finished after its clicks); it starts from the open design's curves
  // unless --draw-empty. --save-drawn writes the drawn design there.
  std::vector<std::vector<float>> drawClicks;
  bool drawEmpty = false;
  std::string saveDrawnPath;
  bool sizeRun = false; // screenshot: the open design at every size of the default chart, in the Size run window
  // Measurement changes (cm) applied to the generated body through the live preview, as if the sliders were dragged:
  // before the screenshot (each --measure one step of the drag, a frame apart), or once the first body is ready in
  // the interactive app (which then also rebuilds).
  std::vector<std::vector<std::pair<std::string, double>>> measures;
  bool measureRebuild = false; // screenshot: each step is also a release, which rebuilds the body
  bool grid = false;           // show the population grid (the ten exemplars); screenshots then include the UI
  // Screenshot: replayed left clicks on grid cells (index in the grid's order), one after the other.
  std::vector<int> clickCells;
  // Screenshot: operators run on the open design before the shot, in order: "mutate", "symmetrise",
  // "crossover:EXEMPLAR" (--operator, repeatable), seeded by --seed.
  std::vector<std::string> operators;
  int seed = 1; // operators above, and the evolution run's seed
  // Evolution. --session DIR: open that session folder (its body, streamlines and generations), or with --evolve and
  // no session there yet, the folder a new run goes into. --evolve G: run (or continue the session) up to generation
  // G; a screenshot is taken once G is published and its grid is shown.
  std::string sessionPath;
  int evolveGenerations = -1; // -1: no run on start
  int population = 10;        // n of a new run (Table 1)
  std::string scheme = "optimal";
  int threads = -1; // -1: all hardware threads but one (the UI's)
  // Screenshot: replayed clicks on the star (favourite) button of grid cells, before the run goes on.
  std::vector<int> starCells;
  int pinCell = -1; // screenshot: click grid cell N and pin it for comparison (then --click-cell opens the other)
  int showGeneration = -1;      // screenshot of a session: the grid shows this generation (-1: the newest)
  std::string contactSheetPath; // screenshot: also write the shown grid's contact sheet here
  bool designSpace = false;     // the population window opens on the design-space view (during a run)
  bool evolveBench = false;     // screenshot with --evolve: draw frames while evolving, print their times
  // The 2D pattern view (pattern_view.h) open beside the viewport. Screenshot: --hover-piece N puts the mouse on
  // piece N of the view and --hover-body X,Y on the body at image pixel X,Y, each written as its own PNG beside the
  // screenshot (OUT-hover-piece.png, OUT-hover-body.png) after the one without hover.
  bool patternView = false;
  int hoverPiece = -1;
  std::vector<float> hoverBody; // x, y (image pixels, origin top-left); empty: none
  // Landmarks by hand (Anatomy panel). --landmarks FILE: the landmarks JSON of --body (may name only some; the rest
  // are detected). Screenshot: --place-landmark NAME=X,Y,Z (repeatable) clicks the landmark's Place button in the
  // Anatomy panel, then the viewport where the point (body cm) is seen, as a designer would; --save-landmarks OUT then
  // saves the landmarks JSON through the panel. --detect-again clicks the panel's "Detect again" button after the
  // placing (before the saving).
  std::string landmarksPath;
  std::vector<std::pair<std::string, Eigen::Vector3d>> placeLandmarks;
  std::string saveLandmarksPath;
  bool detectAgain = false;
  bool help = false;
};

// Throws stylevo::Error naming the argument for unknown options, missing values and malformed sizes.
AppOptions parseAppOptions(const std::vector<std::string>& args);
std::string appUsage();

render::ViewPreset parseView(const std::string& text); // throws Error for unknown names

// The measurement a --measure name sets: height, chest, waist, hip, thigh, neck, shoulder_width, arm_length,
// inseam. Throws Error naming the text for any other name.
double BodyMeasurements::*measurementMember(const std::string& name);

} // namespace stylevo::gui
