#version 330 core
// Expands each segment into a screen-space quad that covers a capsule of the line's width (plus one pixel for
// anti-aliasing); the fragment shader cuts the capsule out, so joints between segments are round.
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;
in vec4 gColor[];
in float gWidth[];
uniform mat4 uProj;
uniform vec2 uViewportSize;
noperspective out vec2 fPixel;
flat out vec2 fA;
flat out vec2 fB;
flat out float fHalfWidth;
out vec4 fColor;

void emit(vec4 clip, vec2 pixel, vec4 color) {
  fPixel = pixel;
  fColor = color;
  gl_Position = vec4(pixel / (0.5 * uViewportSize) * clip.w, clip.z, clip.w);
  EmitVertex();
}

void main() {
  vec4 c0 = uProj * gl_in[0].gl_Position;
  vec4 c1 = uProj * gl_in[1].gl_Position;
  if (c0.w <= 1e-4 || c1.w <= 1e-4) return;
  vec2 s0 = c0.xy / c0.w * 0.5 * uViewportSize;
  vec2 s1 = c1.xy / c1.w * 0.5 * uViewportSize;
  float hw = 0.5 * max(gWidth[0], gWidth[1]);
  float grow = hw + 2.5; // room for the outline and the anti-aliased edge
  vec2 d = s1 - s0;
  float len = length(d);
  vec2 dir = len > 1e-4 ? d / len : vec2(1.0, 0.0);
  vec2 nrm = vec2(-dir.y, dir.x);
  fA = s0;
  fB = s1;
  fHalfWidth = hw;
  emit(c0, s0 - dir * grow - nrm * grow, gColor[0]);
  fA = s0; fB = s1; fHalfWidth = hw;
  emit(c0, s0 - dir * grow + nrm * grow, gColor[0]);
  fA = s0; fB = s1; fHalfWidth = hw;
  emit(c1, s1 + dir * grow - nrm * grow, gColor[1]);
  fA = s0; fB = s1; fHalfWidth = hw;
  emit(c1, s1 + dir * grow + nrm * grow, gColor[1]);
  EndPrimitive();
}
