#version 330 core
layout(location = 0) in vec3 aPosition;
uniform mat4 uViewProj;
uniform mat4 uLightViewProj;
out vec3 vPosition;
out vec4 vLightPos;
void main() {
  vPosition = aPosition;
  vLightPos = uLightViewProj * vec4(aPosition, 1.0);
  gl_Position = uViewProj * vec4(aPosition, 1.0);
}
