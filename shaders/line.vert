#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec4 aColor;
layout(location = 2) in float aWidth;
uniform mat4 uView;
uniform float uEyeOffset;
out vec4 gColor;
out float gWidth;
void main() {
  vec4 p = uView * vec4(aPosition, 1.0);
  // Depth bias in eye space: pull towards the eye so lines lying on the surface are never hidden by it.
  p.xyz += normalize(-p.xyz) * uEyeOffset;
  gl_Position = p;
  gColor = aColor;
  gWidth = aWidth;
}
