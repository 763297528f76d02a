#version 330 core
// Studio backdrop: vertical gradient with a soft vignette and a little dither against banding.
in vec2 vUv;
uniform vec3 uTop;
uniform vec3 uBottom;
out vec4 fragColor;
void main() {
  float t = smoothstep(0.0, 1.0, vUv.y);
  vec3 c = mix(uBottom, uTop, t);
  vec2 d = vUv - vec2(0.5, 0.62);
  float vignette = 1.0 - 0.35 * dot(d, d);
  c *= vignette;
  float noise = fract(sin(dot(gl_FragCoord.xy, vec2(12.9898, 78.233))) * 43758.5453);
  c += (noise - 0.5) / 255.0;
  fragColor = vec4(c, 1.0);
}
