#include "render/scene_renderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "render/mesh.h"

namespace swarm3d::render {

namespace {

using engine::Vec3;

// per-instance and per-vertex layouts (floats)
constexpr int kLineFloats = 7;    // x y z r g b a
constexpr int kSphereFloats = 8;  // x y z radius r g b a
constexpr int kMeshFloats = 10;   // x y z scale yaw pitch r g b a

// sphere shading modes of the impostor program
constexpr int kSolid = 0;
constexpr int kShell = 1;
constexpr int kDisc = 2;

constexpr const char* kLineVs = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec4 a_colour;
uniform mat4 u_view_proj;
out vec4 v_colour;
void main() {
  v_colour = a_colour;
  gl_Position = u_view_proj * vec4(a_pos, 1.0);
}
)";

constexpr const char* kLineFs = R"(#version 330 core
in vec4 v_colour;
out vec4 o_colour;
void main() { o_colour = v_colour; }
)";

// camera-facing quads shaded as spheres
constexpr const char* kSphereVs = R"(#version 330 core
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

constexpr const char* kSphereFs = R"(#version 330 core
in vec2 v_uv;
in vec4 v_colour;
uniform int u_mode;
uniform vec3 u_light_view;
out vec4 o_colour;
void main() {
  float r = length(v_uv);
  if (r > 1.0) discard;
  float edge = 1.0 - smoothstep(1.0 - min(fwidth(r), 0.5), 1.0, r);
  vec3 n = vec3(v_uv, sqrt(max(0.0, 1.0 - r * r)));
  if (u_mode == 0) {
    float diffuse = max(dot(n, u_light_view), 0.0);
    float spec = pow(max(dot(reflect(-u_light_view, n), vec3(0.0, 0.0, 1.0)), 0.0), 24.0);
    o_colour = vec4(v_colour.rgb * (0.30 + 0.75 * diffuse) + vec3(0.22 * spec), v_colour.a * edge);
  } else if (u_mode == 1) {
    float rim = 1.0 - n.z;
    o_colour = vec4(v_colour.rgb, v_colour.a * (0.30 + 0.70 * rim * rim) * edge);
  } else {
    float ring = smoothstep(0.62, 0.78, r);
    o_colour = vec4(mix(v_colour.rgb, v_colour.rgb * 0.35, ring), v_colour.a * edge);
  }
}
)";

// eq. 2: the nose (model +x) points along c = (cosθ cosψ, cosθ sinψ, −sinθ), so the model is
// turned by R = Rz(ψ)·Ry(θ), Ry taking x to (cosθ, 0, −sinθ) (positive pitch is nose down)
constexpr const char* kMeshVs = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 i_pos_scale;
layout(location = 3) in vec2 i_yaw_pitch;
layout(location = 4) in vec4 i_colour;
uniform mat4 u_view_proj;
out vec3 v_normal;
out vec4 v_colour;
void main() {
  float cy = cos(i_yaw_pitch.x), sy = sin(i_yaw_pitch.x);
  float cp = cos(i_yaw_pitch.y), sp = sin(i_yaw_pitch.y);
  mat3 ry = mat3(cp, 0.0, -sp, 0.0, 1.0, 0.0, sp, 0.0, cp);
  mat3 rz = mat3(cy, sy, 0.0, -sy, cy, 0.0, 0.0, 0.0, 1.0);
  mat3 r = rz * ry;
  v_normal = r * a_normal;
  v_colour = i_colour;
  gl_Position = u_view_proj * vec4(i_pos_scale.xyz + r * (a_pos * i_pos_scale.w), 1.0);
}
)";

constexpr const char* kMeshFs = R"(#version 330 core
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

// the key light, from above and behind the default camera
const Vec3 kLightDir = engine::Normalized(Vec3{-0.35, -0.55, 0.75});

void Push(std::vector<float>& out, const Vec3& p) {
  out.push_back(static_cast<float>(p.x));
  out.push_back(static_cast<float>(p.y));
  out.push_back(static_cast<float>(p.z));
}

void Push(std::vector<float>& out, Rgb c, float alpha) {
  out.insert(out.end(), {c.r, c.g, c.b, alpha});
}

void AddLine(std::vector<float>& out, const Vec3& a, const Vec3& b, Rgb c, float alpha_a,
             float alpha_b) {
  Push(out, a);
  Push(out, c, alpha_a);
  Push(out, b);
  Push(out, c, alpha_b);
}

void AddSphere(std::vector<float>& out, const Vec3& p, double radius_m, Rgb c, float alpha) {
  Push(out, p);
  out.push_back(static_cast<float>(radius_m));
  Push(out, c, alpha);
}

unsigned Compile(const GlApi& gl, GLenum kind, const char* source, const char* name) {
  const GLuint shader = gl.CreateShader(kind);
  gl.ShaderSource(shader, 1, &source, nullptr);
  gl.CompileShader(shader);
  GLint ok = 0;
  gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    gl.GetShaderInfoLog(shader, sizeof(log), nullptr, log);
    gl.DeleteShader(shader);
    throw std::runtime_error(std::string("render: shader ") + name + " does not compile: " + log);
  }
  return shader;
}

unsigned Link(const GlApi& gl, const char* vs, const char* fs, const char* name) {
  const unsigned v = Compile(gl, GL_VERTEX_SHADER, vs, name);
  const unsigned f = Compile(gl, GL_FRAGMENT_SHADER, fs, name);
  const GLuint program = gl.CreateProgram();
  gl.AttachShader(program, v);
  gl.AttachShader(program, f);
  gl.LinkProgram(program);
  gl.DeleteShader(v);
  gl.DeleteShader(f);
  GLint ok = 0;
  gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    gl.GetProgramInfoLog(program, sizeof(log), nullptr, log);
    gl.DeleteProgram(program);
    throw std::runtime_error(std::string("render: program ") + name + " does not link: " + log);
  }
  return program;
}

void SetMatrix(const GlApi& gl, unsigned program, const char* name, const Mat4& m) {
  std::array<float, 16> f{};
  for (size_t i = 0; i < 16; ++i) f[i] = static_cast<float>(m.m[i]);
  gl.UniformMatrix4fv(gl.GetUniformLocation(program, name), 1, GL_FALSE, f.data());
}

void SetVec3(const GlApi& gl, unsigned program, const char* name, const Vec3& v) {
  gl.Uniform3f(gl.GetUniformLocation(program, name), static_cast<float>(v.x),
               static_cast<float>(v.y), static_cast<float>(v.z));
}

void FloatAttrib(const GlApi& gl, unsigned index, int size, int stride_floats, int offset_floats,
                 unsigned divisor) {
  gl.EnableVertexAttribArray(index);
  gl.VertexAttribPointer(index, size, GL_FLOAT, GL_FALSE,
                         static_cast<GLsizei>(stride_floats * sizeof(float)),
                         reinterpret_cast<const void*>(offset_floats * sizeof(float)));
  gl.VertexAttribDivisor(index, divisor);
}

}  // namespace

struct SceneRenderer::Programs {
  unsigned lines = 0;
  unsigned spheres = 0;
  unsigned meshes = 0;
};

struct SceneRenderer::Buffers {
  unsigned line_vao = 0, line_vbo = 0;
  unsigned sphere_vao = 0, corner_vbo = 0, sphere_vbo = 0;
  unsigned uav_vao = 0, uav_vbo = 0;
  unsigned auv_vao = 0, auv_vbo = 0;
  unsigned mesh_instance_vbo = 0;
};

void TrailHistory::Record(const engine::Snapshot& snapshot, int max_points) {
  const size_t keep = static_cast<size_t>(std::max(0, max_points));
  auto append = [keep](std::deque<Vec3>& trail, const Vec3& p) {
    trail.push_back(p);
    while (trail.size() > keep) trail.pop_front();
  };
  vehicles_.resize(snapshot.vehicles.size());
  for (size_t i = 0; i < snapshot.vehicles.size(); ++i) {
    append(vehicles_[i], snapshot.vehicles[i].pose.position_m);
  }
  targets_.resize(snapshot.targets.size());
  for (size_t i = 0; i < snapshot.targets.size(); ++i) {
    if (snapshot.targets[i].kind != engine::TargetKind::kStatic) {
      append(targets_[i], snapshot.targets[i].position_m);
    }
  }
}

double MarkerSize(const engine::Snapshot& snapshot) {
  double size_m = 0.018 * engine::Norm(snapshot.region.Size());
  if (snapshot.sensing_range_m > 0) size_m = std::min(size_m, 0.4 * snapshot.sensing_range_m);
  const double n = static_cast<double>(snapshot.vehicles.size());
  if (n > 400) size_m *= std::max(0.3, std::sqrt(400.0 / n));
  return size_m;
}

std::vector<LegendEntry> Legend(const engine::Snapshot& snapshot,
                                const engine::Overlay& overlay,
                                const RenderSpec& spec) {
  std::vector<LegendEntry> legend;
  bool failed = false;
  for (const auto& v : snapshot.vehicles) failed = failed || !v.alive;
  if (!snapshot.vehicles.empty()) {
    legend.push_back({palette::kVehicle,
                      spec.medium == engine::Medium::kWater ? "AUV" : "UAV"});
  }
  if (failed) legend.push_back({palette::kFailed, "failed"});
  bool hidden = false, found = false;
  for (const auto& t : snapshot.targets) (t.found ? found : hidden) = true;
  if (hidden) legend.push_back({palette::kTargetHidden, "target not found"});
  if (found) legend.push_back({palette::kTargetFound, "target found"});
  if (spec.show_grid) {
    bool styles[4] = {false, false, false, false};
    for (const auto& p : overlay.points) styles[static_cast<int>(p.style)] = true;
    if (styles[0]) legend.push_back({palette::kVacant, "vertex vacant"});
    if (styles[1]) legend.push_back({palette::kOccupied, "vertex occupied"});
    if (styles[2]) legend.push_back({palette::kSlot, "formation slot"});
    if (styles[3]) legend.push_back({palette::kGoal, "goal"});
  }
  return legend;
}

SceneRenderer::SceneRenderer(OsmesaContext& context, bool multisample)
    : context_(context), gl_(context.Gl()), programs_(std::make_unique<Programs>()),
      buffers_(std::make_unique<Buffers>()) {
  context_.MakeCurrent();
  const Mesh uav = LoadObjMesh(AssetPath("uav.obj"));
  const Mesh auv = LoadObjMesh(AssetPath("auv.obj"));
  uav_vertices_ = uav.VertexCount();
  auv_vertices_ = auv.VertexCount();

  programs_->lines = Link(gl_, kLineVs, kLineFs, "lines");
  programs_->spheres = Link(gl_, kSphereVs, kSphereFs, "spheres");
  programs_->meshes = Link(gl_, kMeshVs, kMeshFs, "meshes");

  Buffers& b = *buffers_;
  // lines: one interleaved stream
  gl_.GenVertexArrays(1, &b.line_vao);
  gl_.GenBuffers(1, &b.line_vbo);
  gl_.BindVertexArray(b.line_vao);
  gl_.BindBuffer(GL_ARRAY_BUFFER, b.line_vbo);
  FloatAttrib(gl_, 0, 3, kLineFloats, 0, 0);
  FloatAttrib(gl_, 1, 4, kLineFloats, 3, 0);

  // impostor spheres: a unit quad and per-instance centre, radius and colour
  const float corners[] = {-1, -1, 1, -1, -1, 1, 1, 1};
  gl_.GenVertexArrays(1, &b.sphere_vao);
  gl_.GenBuffers(1, &b.corner_vbo);
  gl_.GenBuffers(1, &b.sphere_vbo);
  gl_.BindVertexArray(b.sphere_vao);
  gl_.BindBuffer(GL_ARRAY_BUFFER, b.corner_vbo);
  gl_.BufferData(GL_ARRAY_BUFFER, sizeof(corners), corners, GL_STATIC_DRAW);
  FloatAttrib(gl_, 0, 2, 2, 0, 0);
  gl_.BindBuffer(GL_ARRAY_BUFFER, b.sphere_vbo);
  FloatAttrib(gl_, 1, 4, kSphereFloats, 0, 1);
  FloatAttrib(gl_, 2, 4, kSphereFloats, 4, 1);

  // meshes: interleaved position + normal, then the shared instance stream
  gl_.GenBuffers(1, &b.mesh_instance_vbo);
  auto make_mesh = [&](const Mesh& mesh, unsigned& vao, unsigned& vbo) {
    std::vector<float> interleaved;
    interleaved.reserve(mesh.positions.size() * 2);
    for (size_t i = 0; i < mesh.positions.size(); i += 3) {
      interleaved.insert(interleaved.end(), mesh.positions.begin() + static_cast<long>(i),
                         mesh.positions.begin() + static_cast<long>(i) + 3);
      interleaved.insert(interleaved.end(), mesh.normals.begin() + static_cast<long>(i),
                         mesh.normals.begin() + static_cast<long>(i) + 3);
    }
    gl_.GenVertexArrays(1, &vao);
    gl_.GenBuffers(1, &vbo);
    gl_.BindVertexArray(vao);
    gl_.BindBuffer(GL_ARRAY_BUFFER, vbo);
    gl_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(interleaved.size() * sizeof(float)),
                   interleaved.data(), GL_STATIC_DRAW);
    FloatAttrib(gl_, 0, 3, 6, 0, 0);
    FloatAttrib(gl_, 1, 3, 6, 3, 0);
    gl_.BindBuffer(GL_ARRAY_BUFFER, b.mesh_instance_vbo);
    FloatAttrib(gl_, 2, 4, kMeshFloats, 0, 1);
    FloatAttrib(gl_, 3, 2, kMeshFloats, 4, 1);
    FloatAttrib(gl_, 4, 4, kMeshFloats, 6, 1);
  };
  make_mesh(uav, b.uav_vao, b.uav_vbo);
  make_mesh(auv, b.auv_vao, b.auv_vbo);
  gl_.BindVertexArray(0);

  // on request, a 4× multisampled target, resolved into the osmesa buffer after each frame
  GLint max_samples = 1;
  gl_.GetIntegerv(GL_MAX_SAMPLES, &max_samples);
  if (multisample && max_samples >= 4) {
    gl_.GenFramebuffers(1, &msaa_fbo_);
    gl_.GenRenderbuffers(1, &msaa_colour_);
    gl_.GenRenderbuffers(1, &msaa_depth_);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_);
    gl_.BindRenderbuffer(GL_RENDERBUFFER, msaa_colour_);
    gl_.RenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_RGBA8, context_.Width(),
                                       context_.Height());
    gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                msaa_colour_);
    gl_.BindRenderbuffer(GL_RENDERBUFFER, msaa_depth_);
    gl_.RenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_DEPTH_COMPONENT24,
                                       context_.Width(), context_.Height());
    gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                                msaa_depth_);
    if (gl_.CheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE) samples_ = 4;
    gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
  }
  const GLenum error = gl_.GetError();
  if (error != GL_NO_ERROR) {
    throw std::runtime_error("render: GL error " + std::to_string(error) +
                             " while setting up the scene renderer");
  }
}

SceneRenderer::~SceneRenderer() {
  context_.MakeCurrent();
  Buffers& b = *buffers_;
  const unsigned vaos[] = {b.line_vao, b.sphere_vao, b.uav_vao, b.auv_vao};
  const unsigned vbos[] = {b.line_vbo, b.corner_vbo, b.sphere_vbo, b.uav_vbo, b.auv_vbo,
                           b.mesh_instance_vbo};
  gl_.DeleteVertexArrays(4, vaos);
  gl_.DeleteBuffers(6, vbos);
  gl_.DeleteProgram(programs_->lines);
  gl_.DeleteProgram(programs_->spheres);
  gl_.DeleteProgram(programs_->meshes);
  if (msaa_fbo_ != 0) gl_.DeleteFramebuffers(1, &msaa_fbo_);
  const unsigned rbs[] = {msaa_colour_, msaa_depth_};
  gl_.DeleteRenderbuffers(2, rbs);
}

void SceneRenderer::DrawLines(const std::vector<float>& vertices, float width_px) {
  if (vertices.empty()) return;
  gl_.UseProgram(programs_->lines);
  gl_.BindVertexArray(buffers_->line_vao);
  gl_.BindBuffer(GL_ARRAY_BUFFER, buffers_->line_vbo);
  gl_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)),
                 vertices.data(), GL_STREAM_DRAW);
  gl_.LineWidth(width_px);
  gl_.DrawArrays(GL_LINES, 0, static_cast<GLsizei>(vertices.size() / kLineFloats));
}

void SceneRenderer::DrawSpheres(const std::vector<float>& instances, int mode) {
  if (instances.empty()) return;
  gl_.UseProgram(programs_->spheres);
  gl_.Uniform1i(gl_.GetUniformLocation(programs_->spheres, "u_mode"), mode);
  gl_.Uniform1f(gl_.GetUniformLocation(programs_->spheres, "u_min_px"), mode == kShell ? 0.0f : 1.6f);
  gl_.BindVertexArray(buffers_->sphere_vao);
  gl_.BindBuffer(GL_ARRAY_BUFFER, buffers_->sphere_vbo);
  gl_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(instances.size() * sizeof(float)),
                 instances.data(), GL_STREAM_DRAW);
  gl_.DrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4,
                          static_cast<GLsizei>(instances.size() / kSphereFloats));
}

void SceneRenderer::DrawMeshes(const std::vector<float>& instances, bool water) {
  if (instances.empty()) return;
  gl_.UseProgram(programs_->meshes);
  gl_.BindVertexArray(water ? buffers_->auv_vao : buffers_->uav_vao);
  gl_.BindBuffer(GL_ARRAY_BUFFER, buffers_->mesh_instance_vbo);
  gl_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(instances.size() * sizeof(float)),
                 instances.data(), GL_STREAM_DRAW);
  gl_.DrawArraysInstanced(GL_TRIANGLES, 0, water ? auv_vertices_ : uav_vertices_,
                          static_cast<GLsizei>(instances.size() / kMeshFloats));
}

void SceneRenderer::Draw(const engine::Snapshot& snapshot, const engine::Overlay& overlay,
                         const Camera& camera, const RenderSpec& spec,
                         const TrailHistory* trails) {
  context_.MakeCurrent();
  const int width = context_.Width();
  const int height = context_.Height();
  const Mat4 view = ViewMatrix(camera);
  const Mat4 view_proj = ProjectionMatrix(camera, static_cast<double>(width) / height) * view;
  const Vec3 cam_right{view(0, 0), view(0, 1), view(0, 2)};
  const Vec3 cam_up{view(1, 0), view(1, 1), view(1, 2)};
  const Vec3 light_view{
      view(0, 0) * kLightDir.x + view(0, 1) * kLightDir.y + view(0, 2) * kLightDir.z,
      view(1, 0) * kLightDir.x + view(1, 1) * kLightDir.y + view(1, 2) * kLightDir.z,
      view(2, 0) * kLightDir.x + view(2, 1) * kLightDir.y + view(2, 2) * kLightDir.z};
  for (unsigned program : {programs_->lines, programs_->spheres, programs_->meshes}) {
    gl_.UseProgram(program);
    SetMatrix(gl_, program, "u_view_proj", view_proj);
  }
  gl_.UseProgram(programs_->spheres);
  SetVec3(gl_, programs_->spheres, "u_cam_right", cam_right);
  SetVec3(gl_, programs_->spheres, "u_cam_up", cam_up);
  SetVec3(gl_, programs_->spheres, "u_light_view", light_view);
  const Mat4 projection = ProjectionMatrix(camera, static_cast<double>(width) / height);
  gl_.Uniform1f(gl_.GetUniformLocation(programs_->spheres, "u_proj_y"),
                static_cast<float>(projection(1, 1)));
  gl_.Uniform1f(gl_.GetUniformLocation(programs_->spheres, "u_viewport_h"),
                static_cast<float>(height));
  gl_.UseProgram(programs_->meshes);
  SetVec3(gl_, programs_->meshes, "u_light", kLightDir);

  // clear the target: multisampled unless thousands of impostors make it too slow
  const bool msaa = samples_ > 1 && snapshot.vehicles.size() <= kMaxMeshVehicles;
  gl_.BindFramebuffer(GL_FRAMEBUFFER, msaa ? msaa_fbo_ : 0);
  gl_.Viewport(0, 0, width, height);
  gl_.ClearColor(palette::kBackground.r, palette::kBackground.g, palette::kBackground.b, 1.0f);
  gl_.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl_.Enable(GL_DEPTH_TEST);
  gl_.DepthFunc(GL_LEQUAL);
  gl_.Enable(GL_BLEND);
  gl_.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  gl_.DepthMask(GL_TRUE);
  const float line_px = std::max(1.0f, static_cast<float>(height) / 540.0f);
  const double marker_m = MarkerSize(snapshot);

  // region: a faint floor grid and the box edges
  const engine::Box& box = snapshot.region;
  std::vector<float>& lines = lines_;
  lines.clear();
  constexpr int kFloorDivisions = 10;
  for (int i = 1; i < kFloorDivisions; ++i) {
    const double f = static_cast<double>(i) / kFloorDivisions;
    const double x = box.min.x + f * (box.max.x - box.min.x);
    const double y = box.min.y + f * (box.max.y - box.min.y);
    AddLine(lines, {x, box.min.y, box.min.z}, {x, box.max.y, box.min.z}, palette::kFloorGrid, 0.35f,
            0.35f);
    AddLine(lines, {box.min.x, y, box.min.z}, {box.max.x, y, box.min.z}, palette::kFloorGrid, 0.35f,
            0.35f);
  }
  for (int axis = 0; axis < 3; ++axis) {
    for (int corner = 0; corner < 4; ++corner) {
      // the edge along axis through the corner chosen by the other two axes' bits
      Vec3 a = box.min, b = box.min;
      const int u = (axis + 1) % 3, w = (axis + 2) % 3;
      auto set = [&box](Vec3& p, int k, bool high) {
        const double v = high ? box.max[k] : box.min[k];
        (k == 0 ? p.x : k == 1 ? p.y : p.z) = v;
      };
      set(a, u, (corner & 1) != 0);
      set(b, u, (corner & 1) != 0);
      set(a, w, (corner & 2) != 0);
      set(b, w, (corner & 2) != 0);
      set(b, axis, true);
      AddLine(lines, a, b, palette::kBoxEdge, 0.95f, 0.95f);
    }
  }
  DrawLines(lines, line_px);

  // opaque spheres: grid vertices and slots, targets, impostor vehicles
  // (edges fade by alpha: to coverage when multisampled, else blended)
  if (msaa) {
    gl_.Enable(GL_SAMPLE_ALPHA_TO_COVERAGE);
    gl_.Disable(GL_BLEND);
  }
  std::vector<float>& discs = discs_;
  discs.clear();
  if (spec.show_grid) {
    for (const auto& p : overlay.points) {
      switch (p.style) {
        case engine::OverlayPoint::Style::kVacant:
          AddSphere(discs, p.position_m, 0.28 * marker_m, palette::kVacant, 1.0f);
          break;
        case engine::OverlayPoint::Style::kOccupied:
          AddSphere(discs, p.position_m, 0.30 * marker_m, palette::kOccupied, 1.0f);
          break;
        case engine::OverlayPoint::Style::kSlot:
          AddSphere(discs, p.position_m, 0.45 * marker_m, palette::kSlot, 1.0f);
          break;
        case engine::OverlayPoint::Style::kGoal:
          AddSphere(discs, p.position_m, 0.25 * marker_m, palette::kGoal, 1.0f);
          break;
      }
    }
  }
  DrawSpheres(discs, kDisc);
  std::vector<float>& solids = solids_;
  solids.clear();
  for (const auto& t : snapshot.targets) {
    if (!t.inside) continue;
    AddSphere(solids, t.position_m, 0.9 * marker_m,
              t.found ? palette::kTargetFound : palette::kTargetHidden, 1.0f);
  }
  const bool meshes = snapshot.vehicles.size() <= kMaxMeshVehicles;
  std::vector<float>& mesh_instances = mesh_instances_;
  mesh_instances.clear();
  for (const auto& v : snapshot.vehicles) {
    const Rgb colour = v.alive ? palette::kVehicle : palette::kFailed;
    if (!meshes) {
      AddSphere(solids, v.pose.position_m, 0.6 * marker_m, colour, 1.0f);
      continue;
    }
    Push(mesh_instances, v.pose.position_m);
    mesh_instances.insert(mesh_instances.end(),
                          {static_cast<float>(marker_m), static_cast<float>(v.pose.yaw_rad),
                           static_cast<float>(v.pose.pitch_rad)});
    Push(mesh_instances, colour, 1.0f);
  }
  DrawSpheres(solids, kSolid);
  if (msaa) gl_.Disable(GL_SAMPLE_ALPHA_TO_COVERAGE);
  DrawMeshes(mesh_instances, spec.medium == engine::Medium::kWater);

  // translucent passes: trails, links, then sensing spheres, without depth writes
  gl_.Enable(GL_BLEND);
  gl_.DepthMask(GL_FALSE);
  std::vector<float>& faded = faded_;
  faded.clear();
  const bool detail = snapshot.vehicles.size() <= kMaxDetailVehicles;
  if (spec.show_trails && trails != nullptr && detail) {
    auto add_trail = [&faded](const std::deque<Vec3>& trail, Rgb colour) {
      const double n = static_cast<double>(trail.size());
      for (size_t k = 1; k < trail.size(); ++k) {
        const auto a0 = static_cast<float>(0.75 * static_cast<double>(k - 1) / n);
        const auto a1 = static_cast<float>(0.75 * static_cast<double>(k) / n);
        AddLine(faded, trail[k - 1], trail[k], colour, a0, a1);
      }
    };
    const auto& vehicle_trails = trails->Vehicles();
    for (size_t i = 0; i < vehicle_trails.size() && i < snapshot.vehicles.size(); ++i) {
      add_trail(vehicle_trails[i],
                snapshot.vehicles[i].alive ? palette::kVehicle : palette::kFailed);
    }
    const auto& target_trails = trails->Targets();
    for (size_t i = 0; i < target_trails.size() && i < snapshot.targets.size(); ++i) {
      add_trail(target_trails[i],
                snapshot.targets[i].found ? palette::kTargetFound : palette::kTargetHidden);
    }
  }
  if (spec.show_links && snapshot.links.size() <= kMaxLinks) {
    // dense graphs fade so they do not veil the swarm
    const double links = std::max<double>(1.0, static_cast<double>(snapshot.links.size()));
    const auto link_alpha = static_cast<float>(0.30 * std::min(1.0, std::sqrt(150.0 / links)));
    for (const auto& [i, j] : snapshot.links) {
      if (i >= snapshot.vehicles.size() || j >= snapshot.vehicles.size()) continue;
      AddLine(faded, snapshot.vehicles[i].pose.position_m, snapshot.vehicles[j].pose.position_m,
              palette::kLink, link_alpha, link_alpha);
    }
  }
  // llvmpipe draws wide lines as triangles: dense line sets stay one pixel wide
  DrawLines(faded, faded.size() / kLineFloats > 40000 ? 1.0f : line_px);
  if (spec.show_sensing && snapshot.sensing_range_m > 0 && detail) {
    // many overlapping shells thin out, so the middle of a swarm does not turn into fog
    const auto shell_alpha = static_cast<float>(
        0.16 * std::min(1.0, std::sqrt(40.0 / std::max<double>(1.0, snapshot.vehicles.size()))));
    std::vector<float>& shells = shells_;
    shells.clear();
    for (const auto& v : snapshot.vehicles) {
      if (v.alive) {
        AddSphere(shells, v.pose.position_m, snapshot.sensing_range_m, palette::kSensing,
                  shell_alpha);
      }
    }
    DrawSpheres(shells, kShell);
  }
  gl_.DepthMask(GL_TRUE);

  // resolve the samples into the osmesa buffer
  if (msaa) {
    gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo_);
    gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    gl_.BlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
  }
  const GLenum error = gl_.GetError();
  if (error != GL_NO_ERROR) {
    throw std::runtime_error("render: GL error " + std::to_string(error) + " while drawing a frame");
  }
}

}  // namespace swarm3d::render
