// The GLSL programs of the scene renderer (GL 3.3 core, as llvmpipe runs them): flat-coloured
// lines, camera-facing quads shaded as spheres, shells, discs or rings, instanced meshes, and a
// triangle covering the viewport (for full-frame passes).
#pragma once

#include <string>

#include "render/osmesa_context.h"

namespace swarm3d::render {

namespace shaders {

inline constexpr const char* kLineVs = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec4 a_colour;
uniform mat4 u_view_proj;
out vec4 v_colour;
void main() {
  v_colour = a_colour;
  gl_Position = u_view_proj * vec4(a_pos, 1.0);
}
)";

inline constexpr const char* kLineFs = R"(#version 330 core
in vec4 v_colour;
out vec4 o_colour;
void main() { o_colour = v_colour; }
)";

// a triangle covering the viewport, from the vertex index alone (draw 3 vertices, no buffer)
inline constexpr const char* kViewportTriangleVs = R"(#version 330 core
void main() {
  vec2 corner = vec2(float((gl_VertexID & 1) << 2) - 1.0, float((gl_VertexID & 2) << 1) - 1.0);
  gl_Position = vec4(corner, 0.0, 1.0);
}
)";

// camera-facing quads shaded as spheres
inline constexpr const char* kSphereVs = R"(#version 330 core
layout(location = 0) in vec2 a_corner;
layout(location = 1) in vec4 i_sphere;
layout(location = 2) in vec4 i_colour;
uniform mat4 u_view_proj;
uniform vec3 u_cam_right;
uniform vec3 u_cam_up;
uniform float u_proj_y;
uniform float u_viewport_h;
uniform float u_min_px;
out vec2 v_uv;
out vec4 v_colour;
void main() {
  v_uv = a_corner;
  v_colour = i_colour;
  // never smaller than u_min_px pixels in radius, so far-off markers stay visible
  float w = (u_view_proj * vec4(i_sphere.xyz, 1.0)).w;
  float px_per_m = u_proj_y * 0.5 * u_viewport_h / max(w, 1e-6);
  float radius = max(i_sphere.w, u_min_px / px_per_m);
  vec3 p = i_sphere.xyz + (u_cam_right * a_corner.x + u_cam_up * a_corner.y) * radius;
  gl_Position = u_view_proj * vec4(p, 1.0);
}
)";

// one program per shading mode (MODE defined ahead of this text, see SphereFragmentSource):
// llvmpipe runs every side of a branch on a uniform, so a single program paid for all four
inline constexpr const char* kSphereFsBody = R"(
in vec2 v_uv;
in vec4 v_colour;
uniform vec3 u_light_view;
out vec4 o_colour;
void main() {
  float r = length(v_uv);
  if (r > 1.0) discard;
  float edge = 1.0 - smoothstep(1.0 - min(fwidth(r), 0.5), 1.0, r);
#if MODE == 0
  vec3 n = vec3(v_uv, sqrt(max(0.0, 1.0 - r * r)));
  float diffuse = max(dot(n, u_light_view), 0.0);
  float spec = pow(max(dot(reflect(-u_light_view, n), vec3(0.0, 0.0, 1.0)), 0.0), 24.0);
  o_colour = vec4(v_colour.rgb * (0.30 + 0.75 * diffuse) + vec3(0.22 * spec), v_colour.a * edge);
#elif MODE == 1
  float rim = 1.0 - sqrt(max(0.0, 1.0 - r * r));
  o_colour = vec4(v_colour.rgb, v_colour.a * (0.30 + 0.70 * rim * rim) * edge);
#elif MODE == 2
  float ring = smoothstep(0.62, 0.78, r);
  o_colour = vec4(mix(v_colour.rgb, v_colour.rgb * 0.35, ring), v_colour.a * edge);
#else
  // a ring: hollow inside (a vehicle shows through), a dark rim outside for contrast
  float inner = smoothstep(0.74 - min(fwidth(r), 0.2), 0.74, r);
  float rim = smoothstep(0.90, 0.95, r);
  o_colour = vec4(mix(v_colour.rgb, v_colour.rgb * 0.25, rim), v_colour.a * edge * inner);
#endif
}
)";

/// The impostor fragment shader of one mode: 0 solid, 1 shell, 2 disc, 3 ring.
inline std::string SphereFragmentSource(int mode) {
  return "#version 330 core\n#define MODE " + std::to_string(mode) + "\n" + kSphereFsBody;
}

// eq. 2: the nose (model +x) points along c = (cosθ cosψ, cosθ sinψ, −sinθ), so the model is
// turned by R = Rz(ψ)·Ry(θ), Ry taking x to (cosθ, 0, −sinθ) (positive pitch is nose down)
inline constexpr const char* kMeshVs = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 i_pos_scale;
layout(location = 3) in vec4 i_turn;  // cos ψ, sin ψ, cos θ, sin θ
layout(location = 4) in vec4 i_colour;
uniform mat4 u_view_proj;
out vec3 v_normal;
out vec4 v_colour;
void main() {
  float cy = i_turn.x, sy = i_turn.y, cp = i_turn.z, sp = i_turn.w;
  mat3 ry = mat3(cp, 0.0, -sp, 0.0, 1.0, 0.0, sp, 0.0, cp);
  mat3 rz = mat3(cy, sy, 0.0, -sy, cy, 0.0, 0.0, 0.0, 1.0);
  mat3 r = rz * ry;
  v_normal = r * a_normal;
  v_colour = i_colour;
  gl_Position = u_view_proj * vec4(i_pos_scale.xyz + r * (a_pos * i_pos_scale.w), 1.0);
}
)";

inline constexpr const char* kMeshFs = R"(#version 330 core
in vec3 v_normal;
in vec4 v_colour;
uniform vec3 u_light;
out vec4 o_colour;
void main() {
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;
  float key = max(dot(n, u_light), 0.0);
  float fill = max(dot(n, -u_light), 0.0);
  float sky = 0.5 + 0.5 * n.z;
  o_colour = vec4(v_colour.rgb * (0.30 + 0.58 * key + 0.22 * fill + 0.12 * sky), v_colour.a);
}
)";

}  // namespace shaders

/// Compiles and links a vertex and a fragment shader; throws std::runtime_error with the GL log
/// naming the program when either fails.
unsigned LinkProgram(const GlApi& gl, const char* vertex_source, const char* fragment_source,
                     const char* name);

}  // namespace swarm3d::render
