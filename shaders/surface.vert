#version 330 core
// Body surface as a triangle soup (3 vertices per face), so corners can carry per-face colours and the
// barycentric coordinate for the wireframe comes from gl_VertexID.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec4 aColor;
layout(location = 3) in float aScalar;
layout(location = 4) in float aOcclusion;
uniform mat4 uViewProj;
uniform mat4 uLightViewProj;
out vec3 vPosition;
out vec3 vNormal;
out vec4 vColor;
out float vScalar;
out float vOcclusion;
out vec3 vBary;
out vec4 vLightPos;
void main() {
  vPosition = aPosition;
  vNormal = aNormal;
  vColor = aColor;
  vScalar = aScalar;
  vOcclusion = aOcclusion;
  int k = gl_VertexID % 3;
  vBary = vec3(k == 0, k == 1, k == 2);
  vLightPos = uLightViewProj * vec4(aPosition, 1.0);
  gl_Position = uViewProj * vec4(aPosition, 1.0);
}
