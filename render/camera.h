#pragma once
// Orbit camera around a target point, Y up: yaw turns about Y (0 looks at the body's front, which faces +Z),
// pitch tilts up/down. Distances are in scene units (cm).
#include <glm/glm.hpp>

namespace stylevo::render {

enum class ViewPreset { Front, Back, Side, Top };

// Viewport rectangle in framebuffer pixels, origin bottom-left (GL convention).
struct Viewport {
  int x = 0, y = 0, width = 1, height = 1;
  float aspect() const { return height > 0 ? float(width) / float(height) : 1.0f; }
};

struct Ray {
  glm::vec3 origin{0.0f};
  glm::vec3 direction{0.0f, 0.0f, -1.0f}; // unit
};

class OrbitCamera {
public:
  float yaw = 0.0f;                 // radians
  float pitch = 0.0f;               // radians, clamped to (-pi/2, pi/2)
  float distance = 300.0f;          // target to eye
  float fovY = glm::radians(30.0f); // vertical field of view
  glm::vec3 target{0.0f};

  glm::vec3 eye() const;
  glm::vec3 forward() const; // unit, eye to target
  glm::vec3 right() const;
  glm::vec3 up() const;
  glm::mat4 view() const;
  glm::mat4 projection(float aspect) const;

  // Mouse gestures, in pixels of a viewport of the given height.
  void orbit(float dxPixels, float dyPixels);
  void pan(float dxPixels, float dyPixels, float viewportHeight);
  void zoom(float wheelSteps); // positive moves closer

  // Frames the box [lo, hi] in the current view direction with a small margin.
  void fit(const glm::vec3& lo, const glm::vec3& hi, float aspect);
  void setView(ViewPreset preset);

  // Ray through pixel (px, py) given in viewport coordinates with origin top-left (mouse convention).
  Ray ray(float px, float py, const Viewport& vp) const;

  // Scene radius used for clip planes; set by fit().
  float sceneRadius = 100.0f;
};

} // namespace stylevo::render
