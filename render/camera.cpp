#include "render/camera.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace stylevo::render {

namespace {
constexpr float kMaxPitch = 1.5607f; // just under pi/2, keeps the up vector defined
}

glm::vec3 OrbitCamera::forward() const {
  glm::vec3 offset(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
  return -glm::normalize(offset);
}

glm::vec3 OrbitCamera::eye() const {
  return target - forward() * distance;
}

glm::vec3 OrbitCamera::right() const {
  return glm::normalize(glm::vec3(std::cos(yaw), 0.0f, -std::sin(yaw)));
}

glm::vec3 OrbitCamera::up() const {
  return glm::normalize(glm::cross(right(), forward()));
}

glm::mat4 OrbitCamera::view() const {
  return glm::lookAt(eye(), target, up());
}

glm::mat4 OrbitCamera::projection(float aspect) const {
  float nearPlane = std::max(0.05f, distance - 3.0f * sceneRadius);
  nearPlane = std::max(nearPlane, distance * 0.01f);
  float farPlane = distance + 4.0f * sceneRadius;
  return glm::perspective(fovY, aspect, nearPlane, farPlane);
}

void OrbitCamera::orbit(float dxPixels, float dyPixels) {
  yaw -= dxPixels * 0.008f;
  pitch = std::clamp(pitch + dyPixels * 0.008f, -kMaxPitch, kMaxPitch);
}

void OrbitCamera::pan(float dxPixels, float dyPixels, float viewportHeight) {
  float worldPerPixel = 2.0f * distance * std::tan(fovY * 0.5f) / std::max(1.0f, viewportHeight);
  target += (-dxPixels * right() + dyPixels * up()) * worldPerPixel;
}

void OrbitCamera::zoom(float wheelSteps) {
  distance *= std::pow(0.88f, wheelSteps);
  distance = std::clamp(distance, 0.02f * sceneRadius, 40.0f * sceneRadius);
}

void OrbitCamera::fit(const glm::vec3& lo, const glm::vec3& hi, float aspect) {
  target = 0.5f * (lo + hi);
  sceneRadius = std::max(1e-3f, 0.5f * glm::length(hi - lo));
  const glm::vec3 r = right(), u = up(), f = forward();
  float maxX = 0.0f, maxY = 0.0f, maxZ = 0.0f;
  for (int i = 0; i < 8; ++i) {
    glm::vec3 c((i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z);
    glm::vec3 d = c - target;
    maxX = std::max(maxX, std::abs(glm::dot(d, r)));
    maxY = std::max(maxY, std::abs(glm::dot(d, u)));
    maxZ = std::max(maxZ, std::abs(glm::dot(d, f)));
  }
  const float t = std::tan(fovY * 0.5f);
  const float margin = 1.08f;
  distance = margin * std::max(maxY / t, maxX / (t * std::max(aspect, 1e-3f))) + maxZ;
}

void OrbitCamera::setView(ViewPreset preset) {
  switch (preset) {
  case ViewPreset::Front:
    yaw = 0.0f, pitch = 0.0f;
    break;
  case ViewPreset::Back:
    yaw = glm::pi<float>(), pitch = 0.0f;
    break;
  case ViewPreset::Side:
    yaw = glm::half_pi<float>(), pitch = 0.0f;
    break;
  case ViewPreset::Top:
    yaw = 0.0f, pitch = kMaxPitch;
    break;
  }
}

Ray OrbitCamera::ray(float px, float py, const Viewport& vp) const {
  float ndcX = 2.0f * px / std::max(1, vp.width) - 1.0f;
  float ndcY = 1.0f - 2.0f * py / std::max(1, vp.height);
  float t = std::tan(fovY * 0.5f);
  glm::vec3 dir = forward() + ndcX * t * vp.aspect() * right() + ndcY * t * up();
  return Ray{eye(), glm::normalize(dir)};
}

} // namespace stylevo::render
