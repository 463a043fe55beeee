#include "render/camera/camera_shaders.hpp"

namespace sd {

// Material ids must match material::k* in mesh_builder.hpp. Lighting that is exact per vertex
// (flat normals, a directional sun, ambient, signal lamps, emissive parts) and fog are done in
// the vertex shader: llvmpipe's cost is per pixel. Variants (#define, see the renderer):
//   WET: darker roads with a sky reflection; LAMPS: per-pixel headlights and street lights;
//   RAIN: screen-space rain streaks.
const char* const kSceneVertexShader = R"(
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec4 a_normal;
layout(location = 2) in vec4 a_color;
layout(location = 3) in uvec2 a_cls_mat;
layout(location = 4) in uint a_aux;
layout(location = 6) in vec4 i_pose;   // x, y (m, from the scene origin), yaw (rad), z (m)
layout(location = 7) in vec4 i_size;   // length, width, height (m), walk phase (rad)
layout(location = 8) in vec4 i_color;  // paint rgb, brake (0/1)
uniform mat4 u_vp;
uniform int u_mode;  // 0 static, 1 vehicles, 2 pedestrians
uniform vec3 u_cam;
uniform vec3 u_sun_dir;
uniform vec3 u_sun_color;
uniform vec3 u_ambient;
uniform vec3 u_sky_zenith;
uniform vec3 u_sky_horizon;
uniform float u_fog_density;
uniform float u_wet;
uniform float u_lamps;
uniform usampler2D u_signals;
out vec3 v_lit;     // lit colour before fog
out float v_fog;    // fog factor
flat out uint v_cls;
#ifdef LAMPS
out vec3 v_pos;
out vec3 v_albedo;
flat out vec3 v_normal;
#endif
void main() {
  vec3 p = a_pos;
  vec3 n = a_normal.xyz;
  vec3 albedo = a_color.rgb;
  uint mat = a_cls_mat.y;
  float brake = 0.0;
  if (u_mode != 0) {
    if (u_mode == 1) {
      p *= i_size.xyz;
    } else if (a_aux != 0u) {
      float sgn = (a_aux == 1u || a_aux == 4u) ? 1.0 : -1.0;
      float ang = sgn * 0.45 * sin(i_size.w);
      float pivot = a_aux <= 2u ? 0.88 : 1.42;
      float c = cos(ang), s = sin(ang);
      vec2 q = vec2(p.x, p.z - pivot);
      p.x = c * q.x + s * q.y;
      p.z = pivot - s * q.x + c * q.y;
      n = vec3(c * n.x + s * n.z, n.y, -s * n.x + c * n.z);
    }
    float c = cos(i_pose.z), s = sin(i_pose.z);
    p = vec3(c * p.x - s * p.y, s * p.x + c * p.y, p.z) + vec3(i_pose.xy, i_pose.w);
    n = vec3(c * n.x - s * n.y, s * n.x + c * n.y, n.z);
    if (mat == 7u) albedo = i_color.rgb;
    brake = i_color.a;
  }
  n = normalize(n);
  vec3 to_cam = u_cam - p;
  float dist = length(to_cam);
  vec3 vdir = to_cam / max(dist, 1e-4);
  if (mat == 1u) albedo *= 1.0 - 0.5 * u_wet;
  vec3 col = albedo * (u_ambient * (0.7 + 0.3 * n.z) + u_sun_color * max(dot(n, u_sun_dir), 0.0));
  if (mat == 1u || mat == 2u) {
    float k = mat == 1u ? u_wet * 0.75 : 0.35;
    vec3 r = reflect(-vdir, n);
    float fres = 0.05 + 0.95 * pow(1.0 - max(dot(vdir, n), 0.0), 5.0);
    vec3 sky = mix(u_sky_horizon, u_sky_zenith, clamp(r.z * 2.0, 0.0, 1.0));
    col = mix(col, sky, k * fres);
  } else if (mat >= 4u && mat <= 6u) {
    uint st = texelFetch(u_signals, ivec2(int(a_aux % 1024u), int(a_aux / 1024u)), 0).r;
    bool on = (mat == 4u && st == 3u) || (mat == 5u && st == 2u) || (mat == 6u && st == 1u);
    vec3 lit = mat == 4u ? vec3(1.0, 0.08, 0.05) : mat == 5u ? vec3(1.0, 0.75, 0.05) : vec3(0.1, 1.0, 0.45);
    col = on ? lit : albedo * 0.15;
    albedo = vec3(0.0);
  } else if (mat == 3u) {
    col = mix(col, vec3(1.0, 0.92, 0.75) * 1.4, u_lamps);
  } else if (mat == 9u) {
    col = mix(col, vec3(1.2, 1.2, 1.1), u_lamps);
  } else if (mat == 8u) {
    col = brake > 0.5 ? vec3(1.0, 0.08, 0.05) : mix(col, vec3(0.6, 0.05, 0.03), u_lamps);
  }
  v_lit = col;
  v_fog = 1.0 - exp(-u_fog_density * dist);
  v_cls = a_cls_mat.x;
#ifdef LAMPS
  v_pos = p;
  v_albedo = albedo;
  v_normal = n;
#endif
  gl_Position = u_vp * vec4(p, 1.0);
}
)";

const char* const kSceneFragmentShader = R"(
in vec3 v_lit;
in float v_fog;
flat in uint v_cls;
#ifdef LAMPS
in vec3 v_pos;
in vec3 v_albedo;
flat in vec3 v_normal;
uniform float u_lamps;
uniform vec3 u_ego_pos;
uniform vec3 u_ego_fwd;
uniform int u_num_lights;
uniform vec3 u_lights[8];
#endif
#ifdef RAIN
uniform float u_rain;
uniform float u_time;
float Hash(vec2 p) { return fract(sin(dot(p, vec2(12.9898, 78.233))) * 43758.5453); }
#endif
uniform vec3 u_fog_color;
layout(location = 0) out vec4 o_color;
layout(location = 1) out uint o_class;
void main() {
  vec3 col = v_lit;
#ifdef LAMPS
  vec3 d = v_pos - u_ego_pos;
  float dd = dot(d, d);
  vec3 dn = d * inversesqrt(max(dd, 1e-4));
  float cone = smoothstep(0.82, 0.96, dot(dn, u_ego_fwd));
  vec3 light = vec3(1.0, 0.95, 0.85) * (cone * 90.0 / (dd + 9.0)) * max(dot(v_normal, -dn), 0.0);
  for (int i = 0; i < u_num_lights; ++i) {
    vec3 l = u_lights[i] - v_pos;
    float ll = dot(l, l);
    light += vec3(1.0, 0.82, 0.55) * (30.0 / (ll + 4.0)) * max(dot(v_normal, l * inversesqrt(ll)), 0.0);
  }
  col += v_albedo * light * u_lamps;
#endif
  col = mix(col, u_fog_color, v_fog);
#ifdef RAIN
  float x = floor(gl_FragCoord.x * 0.5);
  vec2 cell = vec2(x, floor(gl_FragCoord.y * 0.08 + u_time * 25.0 + Hash(vec2(x, 3.0)) * 50.0));
  if (Hash(cell) > 1.0 - 0.05 * u_rain) col = mix(col, vec3(0.75, 0.78, 0.8), 0.3);
#endif
  o_color = vec4(col, 1.0);
  o_class = v_cls;
}
)";

const char* const kSkyVertexShader = R"(
void main() {
  vec2 p = vec2((gl_VertexID == 1) ? 3.0 : -1.0, (gl_VertexID == 2) ? 3.0 : -1.0);
  gl_Position = vec4(p, 1.0, 1.0);
}
)";

// Variant CLOUDS adds procedural clouds (value noise).
const char* const kSkyFragmentShader = R"(
uniform vec4 u_viewport;  // x, y, w, h (px)
uniform vec4 u_intr;      // fx, fy, cx, cy
uniform mat3 u_cam_rot;   // camera frame -> map frame
uniform vec3 u_sun_dir;
uniform vec3 u_sun_color;
uniform vec3 u_sky_zenith;
uniform vec3 u_sky_horizon;
uniform vec3 u_fog_color;
uniform vec3 u_ground;
uniform float u_cloud;
uniform float u_rain;
uniform float u_time;
layout(location = 0) out vec4 o_color;
layout(location = 1) out uint o_class;
#ifdef CLOUDS
float Hash(vec2 p) { return fract(sin(dot(p, vec2(12.9898, 78.233))) * 43758.5453); }
float Noise(vec2 p) {
  vec2 i = floor(p), f = fract(p);
  vec2 u = f * f * (3.0 - 2.0 * f);
  return mix(mix(Hash(i), Hash(i + vec2(1, 0)), u.x), mix(Hash(i + vec2(0, 1)), Hash(i + vec2(1, 1)), u.x), u.y);
}
#endif
void main() {
  vec2 px = gl_FragCoord.xy - u_viewport.xy;
  vec3 ray = normalize(u_cam_rot * vec3((px.x - u_intr.z) / u_intr.x, (px.y - u_intr.w) / u_intr.y, 1.0));
  vec3 col = mix(u_sky_horizon, u_sky_zenith, sqrt(clamp(ray.z, 0.0, 1.0)));
  float sun = max(dot(ray, u_sun_dir), 0.0);
  float s2 = sun * sun, s4 = s2 * s2, s8 = s4 * s4, s16 = s8 * s8;
  float s256 = s16 * s16; s256 *= s256; s256 *= s256;
  col += u_sun_color * (s256 * s256 * 3.0 + s16 * 0.25);
#ifdef CLOUDS
  vec2 uv = ray.xy / (max(ray.z, 0.0) + 0.08) * 1.6 + vec2(u_time * 0.004, 0.0);
  float c = 0.6 * Noise(uv) + 0.3 * Noise(uv * 2.7) + 0.1 * Noise(uv * 6.1);
  float cover = smoothstep(1.0 - u_cloud, 1.15 - 0.5 * u_cloud, c);
  vec3 cloud = mix(u_sky_horizon, vec3(dot(u_sky_horizon, vec3(0.33))), 0.5) * (1.0 - 0.3 * u_rain);
  col = mix(col, cloud, cover * smoothstep(0.0, 0.08, ray.z));
#endif
  if (ray.z < 0.0) col = mix(u_ground, u_fog_color, 0.8);
  o_color = vec4(col, 1.0);
  o_class = 0u;
}
)";

}  // namespace sd
