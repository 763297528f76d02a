#version 330 core
// Studio shading: wrapped key light with a soft shadow, cool fill, rim light, hemisphere ambient scaled by
// ambient occlusion, a faint sheen; optional anti-aliased wireframe and zero contour of the scalar.
in vec3 vPosition;
in vec3 vNormal;
in vec4 vColor;
in float vScalar;
in float vOcclusion;
in vec3 vBary;
in vec4 vLightPos;
uniform vec3 uEye;
uniform vec3 uKeyDir;
uniform vec3 uFillDir;
uniform vec3 uRimDir;
uniform int uShadows;
uniform float uShadowTexel;
uniform sampler2DShadow uShadowMap;
uniform int uWireframe;
uniform vec3 uWireColor;
uniform int uContour;
uniform float uContourWidth;
uniform vec4 uContourColor;
out vec4 fragColor;

const vec2 kPoisson[12] = vec2[](vec2(-0.326, -0.406), vec2(-0.840, -0.074), vec2(-0.696, 0.457),
                                 vec2(-0.203, 0.621), vec2(0.962, -0.195), vec2(0.473, -0.480),
                                 vec2(0.519, 0.767), vec2(0.185, -0.893), vec2(0.507, 0.064),
                                 vec2(0.896, 0.412), vec2(-0.322, -0.933), vec2(-0.792, -0.598));

vec3 toLinear(vec3 c) { return pow(c, vec3(2.2)); }
vec3 toSrgb(vec3 c) { return pow(c, vec3(1.0 / 2.2)); }

float keyVisibility(vec3 n) {
  if (uShadows == 0) return 1.0;
  vec3 p = vLightPos.xyz / vLightPos.w * 0.5 + 0.5;
  if (p.x <= 0.0 || p.x >= 1.0 || p.y <= 0.0 || p.y >= 1.0 || p.z >= 1.0) return 1.0;
  float slope = 1.0 - clamp(dot(n, uKeyDir), 0.0, 1.0);
  float bias = 0.0008 + 0.003 * slope;
  float sum = 0.0;
  for (int i = 0; i < 12; ++i) sum += texture(uShadowMap, vec3(p.xy + kPoisson[i] * 2.5 * uShadowTexel, p.z - bias));
  return sum / 12.0;
}

void main() {
  vec3 n = normalize(vNormal);
  if (!gl_FrontFacing) n = -n;
  vec3 v = normalize(uEye - vPosition);
  vec3 albedo = toLinear(vColor.rgb);
  float ao = clamp(vOcclusion, 0.0, 1.0);

  float wrap = 0.25;
  float key = max((dot(n, uKeyDir) + wrap) / (1.0 + wrap), 0.0) * keyVisibility(n);
  float fill = max(dot(n, uFillDir), 0.0);
  float rim = pow(1.0 - max(dot(n, v), 0.0), 3.0) * (0.35 + 0.65 * max(dot(n, -uRimDir) * 0.5 + 0.5, 0.0));
  float hemi = 0.5 + 0.5 * n.y;
  vec3 ambient = mix(vec3(0.20, 0.18, 0.17), vec3(0.38, 0.42, 0.50), hemi);
  vec3 h = normalize(uKeyDir + v);
  float spec = pow(max(dot(n, h), 0.0), 48.0) * 0.10 * step(0.0, dot(n, uKeyDir));

  vec3 light = vec3(1.00, 0.96, 0.90) * 1.40 * key + vec3(0.55, 0.65, 0.85) * 0.45 * fill +
               ambient * (0.35 + 0.65 * ao) * 1.1;
  vec3 c = albedo * light * mix(0.55, 1.0, ao) + vec3(0.95, 0.97, 1.0) * (spec + 0.22 * rim) * mix(0.6, 1.0, ao);
  c = c / (1.0 + 0.15 * c); // gentle highlight roll-off
  c = toSrgb(c);

  if (uWireframe == 1) {
    vec3 d = fwidth(vBary);
    vec3 a = smoothstep(vec3(0.0), d * 0.9, vBary);
    float edge = 1.0 - min(min(a.x, a.y), a.z);
    c = mix(c, uWireColor, edge * 0.45);
  }
  if (uContour == 1) {
    float w = max(fwidth(vScalar), 1e-6);
    float dist = abs(vScalar) / w;
    float alpha = 1.0 - smoothstep(0.5 * uContourWidth - 0.75, 0.5 * uContourWidth + 0.75, dist);
    c = mix(c, uContourColor.rgb, alpha * uContourColor.a);
  }
  fragColor = vec4(c, 1.0);
}
