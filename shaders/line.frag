#version 330 core
// Capsule coverage with a one-pixel anti-aliased edge. Lines are drawn twice: an outline pass (uOutline = 1:
// wider, darker) under the colour pass, so overlapping segment joints never show seams.
noperspective in vec2 fPixel;
flat in vec2 fA;
flat in vec2 fB;
flat in float fHalfWidth;
in vec4 fColor;
uniform int uOutline;
uniform float uOutlineWidth;
out vec4 fragColor;
void main() {
  vec2 ab = fB - fA;
  float t = clamp(dot(fPixel - fA, ab) / max(dot(ab, ab), 1e-6), 0.0, 1.0);
  float dist = length(fPixel - (fA + t * ab));
  // Thin lines (streamlines) get no outline.
  if (uOutline == 1 && fHalfWidth < 1.5) discard;
  float radius = fHalfWidth + (uOutline == 1 ? uOutlineWidth : 0.0);
  float coverage = clamp(radius - dist + 0.5, 0.0, 1.0);
  if (coverage <= 0.02) discard;
  vec3 c = uOutline == 1 ? fColor.rgb * 0.35 : fColor.rgb;
  fragColor = vec4(c, fColor.a * coverage * (uOutline == 1 ? 0.8 : 1.0));
}
