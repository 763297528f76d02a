#version 330 core
// Shadow catcher: invisible ground that darkens the backdrop where the key light is blocked, plus a soft contact
// shadow under the body, both fading out with distance from the centre.
in vec3 vPosition;
in vec4 vLightPos;
uniform int uShadows;
uniform float uShadowTexel;
uniform sampler2DShadow uShadowMap;
uniform vec3 uCenter;
uniform float uRadius;
uniform vec2 uFootprint;
out vec4 fragColor;

const vec2 kPoisson[16] = vec2[](vec2(-0.942, -0.399), vec2(0.946, -0.769), vec2(-0.094, -0.929),
                                 vec2(0.345, 0.294), vec2(-0.916, 0.458), vec2(-0.815, -0.879),
                                 vec2(-0.383, 0.277), vec2(0.975, 0.756), vec2(0.443, -0.976),
                                 vec2(0.538, -0.474), vec2(-0.265, -0.419), vec2(0.792, 0.191),
                                 vec2(-0.242, 0.997), vec2(-0.814, 0.914), vec2(0.200, 0.786),
                                 vec2(0.144, -0.141));

void main() {
  float shadow = 0.0;
  if (uShadows == 1) {
    vec3 p = vLightPos.xyz / vLightPos.w * 0.5 + 0.5;
    float lit = 0.0;
    for (int i = 0; i < 16; ++i) lit += texture(uShadowMap, vec3(p.xy + kPoisson[i] * 7.0 * uShadowTexel, p.z - 0.002));
    shadow = 1.0 - lit / 16.0;
  }
  vec2 q = (vPosition.xz - uCenter.xz) / max(uFootprint * 1.25, vec2(1e-3));
  float contact = exp(-2.2 * dot(q, q));
  float fade = 1.0 - smoothstep(0.4 * uRadius, 1.6 * uRadius, length(vPosition.xz - uCenter.xz));
  float alpha = clamp(0.42 * shadow + 0.35 * contact, 0.0, 0.7) * fade;
  fragColor = vec4(vec3(0.03, 0.035, 0.05), alpha);
}
