#pragma once
// A multisampled offscreen framebuffer (colour + depth) that resolves into a single-sampled colour texture: read
// back for headless screenshots and tests, or shown directly with ImGui::Image (thumbnails). Needs a current GL
// context.
#include "render/camera.h"
#include "render/gl.h"

#include <cstdint>
#include <vector>

namespace stylevo::render {

class OffscreenTarget {
public:
  // samples <= 1 means no multisampling. Throws stylevo::Error when the framebuffer is incomplete.
  OffscreenTarget(int width, int height, int samples = 4);
  ~OffscreenTarget();
  OffscreenTarget(const OffscreenTarget&) = delete;
  OffscreenTarget& operator=(const OffscreenTarget&) = delete;

  void bind() const;                                            // binds for drawing
  GLuint framebuffer() const { return msFbo_ ? msFbo_ : fbo_; } // the one bind() binds
  Viewport viewport() const { return Viewport{0, 0, width_, height_}; }
  int width() const { return width_; }
  int height() const { return height_; }
  // Resolves the samples and returns width*height RGBA bytes, rows top to bottom (image order).
  std::vector<std::uint8_t> readRgba() const;
  // Resolves the samples into texture() (call after drawing, before showing it).
  void resolve() const;
  // Copies the resolved colour into the framebuffer `drawFbo` (0: the window's) at the same size, origin bottom-left.
  void blitTo(GLuint drawFbo) const;
  // The resolved colour as a GL_TEXTURE_2D (RGBA8, rows bottom to top as GL draws them: show it with ImGui::Image
  // and uv0 = (0, 1), uv1 = (1, 0)).
  GLuint texture() const { return color_; }

private:
  int width_, height_, samples_;
  GLuint msFbo_ = 0, msColor_ = 0, msDepth_ = 0;
  GLuint fbo_ = 0, color_ = 0, depth_ = 0;
};

} // namespace stylevo::render
