#include "render/scene_renderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "render/mesh.h"
#include "render/shaders.h"

namespace swarm3d::render {

namespace {

using engine::Vec3;

// per-instance and per-vertex layouts (floats)
constexpr int kLineFloats = 7;    // x y z r g b a
constexpr int kSphereFloats = 8;  // x y z radius r g b a
constexpr int kMeshFloats = 12;   // x y z scale cos ψ sin ψ cos θ sin θ r g b a

// sphere shading modes of the impostor programs (shaders::SphereFragmentSource)
constexpr int kSolid = 0;
constexpr int kShell = 1;
constexpr int kDisc = 2;
constexpr int kRing = 3;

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

void SetMatrix(const GlApi& gl, unsigned program, const char* name, const Mat4& m) {
  std::array<float, 16> f{};
  for (size_t i = 0; i < 16; ++i) f[i] = static_cast<float>(m.m[i]);
  gl.UniformMatrix4fv(gl.GetUniformLocation(program, name), 1, GL_FALSE, f.data());
}

void SetVec3(const GlApi& gl, unsigned program, const char* name, const Vec3& v) {
  gl.Uniform3f(gl.GetUniformLocation(program, name), static_cast<float>(v.x),
               static_cast<float>(v.y), static_cast<float>(v.z));
}

// one coordinate (row 0 x, 1 y, 3 w) of point p in clip space
double ClipRow(const Mat4& m, int row, const Vec3& p) {
  return m(row, 0) * p.x + m(row, 1) * p.y + m(row, 2) * p.z + m(row, 3);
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

namespace {

// How each overlay style looks and what the legend calls it unless the algorithm says, in Style
// order (the one place a style's look is written down)
struct MarkLook {
  Rgb colour;
  const char* generic_label;
  double radius_share;  // of the vehicle marker's size
  float alpha;
  bool ring;  // a ring round a vehicle on it, else a dot
};
constexpr MarkLook kMarkLooks[engine::OverlayPoint::kStyleCount] = {
    {palette::kVacant, "vertex vacant", 0.30, 1.0f, false},
    {palette::kOccupied, "vertex occupied", 0.70, 0.95f, true},
    {palette::kSlot, "formation slot", 0.80, 0.95f, true},
    {palette::kGoal, "goal", 0.25, 1.0f, false},
    {palette::kFictitious, "fictitious target", 0.22, 1.0f, false},
    {palette::kOccupied, "vertex visited", 0.30, 1.0f, false},
};

const MarkLook& LookOf(engine::OverlayPoint::Style style) {
  return kMarkLooks[static_cast<size_t>(style)];
}

}  // namespace

Rgb StyleColour(engine::OverlayPoint::Style style) { return LookOf(style).colour; }

struct SceneRenderer::Programs {
  unsigned lines = 0;
  std::array<unsigned, 4> spheres{};  ///< by mode: kSolid, kShell, kDisc, kRing
  unsigned meshes = 0;
};

struct SceneRenderer::Buffers {
  unsigned line_vao = 0, line_vbo = 0;
  unsigned sphere_vao = 0, corner_vbo = 0, sphere_vbo = 0;
  std::array<unsigned, 4> mesh_vao{}, mesh_vbo{};  ///< by DrawMeshes slot
  unsigned mesh_instance_vbo = 0;
};

double MarkerSize(const engine::Snapshot& snapshot, double view_marker_m) {
  double size_m = view_marker_m > 0 ? view_marker_m : 0.018 * engine::Norm(snapshot.region.Size());
  if (snapshot.sensing_range_m > 0) size_m = std::min(size_m, 0.4 * snapshot.sensing_range_m);
  const double n = static_cast<double>(snapshot.vehicles.size());
  if (n > 400) size_m *= std::max(0.3, std::sqrt(400.0 / n));
  return size_m;
}

std::vector<LegendEntry> Legend(const engine::Snapshot& snapshot, const engine::Overlay& overlay,
                                const RenderSpec& spec) {
  std::vector<LegendEntry> legend;
  bool failed = false;
  for (const auto& v : snapshot.vehicles) failed = failed || !v.alive;
  if (!snapshot.vehicles.empty()) {
    const char* kind = spec.medium == engine::Medium::kWater ? "AUV" : "UAV";
    std::string name = spec.vehicle_label;  // "fixed_wing" reads "fixed wing UAV"
    std::replace(name.begin(), name.end(), '_', ' ');
    legend.push_back({palette::kVehicle, name.empty() ? std::string(kind) : name + " " + kind});
  }
  if (failed) legend.push_back({palette::kFailed, "failed"});
  bool hidden = false, found = false;
  for (const auto& t : snapshot.targets) {
    if (t.inside) (t.found ? found : hidden) = true;
  }
  if (hidden) legend.push_back({palette::kTargetHidden, "target not found"});
  if (found) legend.push_back({palette::kTargetFound, "target found"});
  if (spec.show_grid) {
    // in Style order, each named by the algorithm when it says what the style means
    std::array<bool, engine::OverlayPoint::kStyleCount> drawn{};
    for (const auto& p : overlay.points) drawn[static_cast<size_t>(p.style)] = true;
    for (size_t k = 0; k < drawn.size(); ++k) {
      if (!drawn[k]) continue;
      const std::string& label = overlay.labels[k];
      legend.push_back({kMarkLooks[k].colour, label.empty() ? kMarkLooks[k].generic_label : label});
    }
  }
  return legend;
}

SceneRenderer::SceneRenderer(OsmesaContext& context, bool multisample)
    : context_(context),
      gl_(context.Gl()),
      programs_(std::make_unique<Programs>()),
      buffers_(std::make_unique<Buffers>()) {
  context_.MakeCurrent();
  const Mesh uav = LoadObjMesh(AssetPath("uav.obj"));
  const Mesh auv = LoadObjMesh(AssetPath("auv.obj"));
  // a vehicle a few pixels long shows no more than 8 cubes along its length: 100 triangles of
  // the UAV's 272, 62 of the AUV's 204 (a frame's meshes cost ~0.2 µs a triangle on llvmpipe)
  constexpr int kCoarseCells = 8;
  const std::array<Mesh, 4> meshes{uav, Simplified(uav, kCoarseCells), auv,
                                   Simplified(auv, kCoarseCells)};

  programs_->lines = LinkProgram(gl_, shaders::kLineVs, shaders::kLineFs, "lines");
  for (int mode = 0; mode < 4; ++mode) {
    const std::string fs = shaders::SphereFragmentSource(mode);
    programs_->spheres[static_cast<size_t>(mode)] =
        LinkProgram(gl_, shaders::kSphereVs, fs.c_str(), "spheres");
  }
  programs_->meshes = LinkProgram(gl_, shaders::kMeshVs, shaders::kMeshFs, "meshes");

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
    FloatAttrib(gl_, 3, 4, kMeshFloats, 4, 1);
    FloatAttrib(gl_, 4, 4, kMeshFloats, 8, 1);
  };
  for (size_t slot = 0; slot < meshes.size(); ++slot) {
    make_mesh(meshes[slot], b.mesh_vao[slot], b.mesh_vbo[slot]);
    mesh_vertices_[slot] = meshes[slot].VertexCount();
  }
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
    gl_.RenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_DEPTH_COMPONENT24, context_.Width(),
                                       context_.Height());
    gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, msaa_depth_);
    if (gl_.CheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE) samples_ = 4;
    gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
  }
  const GLenum error = gl_.GetError();
  if (error != GL_NO_ERROR) {
    throw std::runtime_error("render: GL error " + std::to_string(error) +
                             " while setting up the scene renderer");
  }
  shell_layer_ = std::make_unique<HalfResLayer>(gl_, context_.Width(), context_.Height());
}

SceneRenderer::~SceneRenderer() {
  context_.MakeCurrent();
  shell_layer_.reset();
  Buffers& b = *buffers_;
  const unsigned vaos[] = {b.line_vao, b.sphere_vao};
  const unsigned vbos[] = {b.line_vbo, b.corner_vbo, b.sphere_vbo, b.mesh_instance_vbo};
  gl_.DeleteVertexArrays(2, vaos);
  gl_.DeleteBuffers(4, vbos);
  gl_.DeleteVertexArrays(static_cast<GLsizei>(b.mesh_vao.size()), b.mesh_vao.data());
  gl_.DeleteBuffers(static_cast<GLsizei>(b.mesh_vbo.size()), b.mesh_vbo.data());
  gl_.DeleteProgram(programs_->lines);
  for (unsigned program : programs_->spheres) gl_.DeleteProgram(program);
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
  // far-off markers keep a size at which they can be seen; a ring needs room for its hole
  const float min_px = mode == kShell ? 0.0f : mode == kRing ? 5.0f : 1.6f;
  const unsigned program = programs_->spheres[static_cast<size_t>(mode)];
  gl_.UseProgram(program);
  gl_.Uniform1f(gl_.GetUniformLocation(program, "u_min_px"), min_px);
  gl_.BindVertexArray(buffers_->sphere_vao);
  gl_.BindBuffer(GL_ARRAY_BUFFER, buffers_->sphere_vbo);
  gl_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(instances.size() * sizeof(float)),
                 instances.data(), GL_STREAM_DRAW);
  gl_.DrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4,
                          static_cast<GLsizei>(instances.size() / kSphereFloats));
}

void SceneRenderer::DrawMeshes(const std::vector<float>& instances, size_t slot) {
  if (instances.empty()) return;
  gl_.UseProgram(programs_->meshes);
  gl_.BindVertexArray(buffers_->mesh_vao[slot]);
  gl_.BindBuffer(GL_ARRAY_BUFFER, buffers_->mesh_instance_vbo);
  gl_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(instances.size() * sizeof(float)),
                 instances.data(), GL_STREAM_DRAW);
  gl_.DrawArraysInstanced(GL_TRIANGLES, 0, mesh_vertices_[slot],
                          static_cast<GLsizei>(instances.size() / kMeshFloats));
}

bool SceneRenderer::DrawShellLayer(const engine::Snapshot& snapshot, const Mat4& view_proj,
                                   const Mat4& projection) {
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
  // a hundred shells cover the swarm several times over: at full size their fragments were the
  // largest cost of the coverage demo's frames, and they are soft enough for a quarter of them
  const PixelRect area = ShellArea(shells, view_proj, projection);
  if (area.Empty()) return false;
  shell_layer_->Begin(area);
  DrawSpheres(shells, kShell);
  shell_layer_->End();
  return true;
}

PixelRect SceneRenderer::ShellArea(const std::vector<float>& shells, const Mat4& view_proj,
                                   const Mat4& projection) const {
  const int width = context_.Width(), height = context_.Height();
  const PixelRect frame{0, 0, width, height};
  double x0 = width, y0 = height, x1 = 0, y1 = 0;
  for (size_t k = 0; k + kSphereFloats <= shells.size(); k += kSphereFloats) {
    const Vec3 p{shells[k], shells[k + 1], shells[k + 2]};
    const double radius_m = shells[k + 3];
    const double cx = ClipRow(view_proj, 0, p), cy = ClipRow(view_proj, 1, p);
    const double w = ClipRow(view_proj, 3, p);
    // the impostor quad faces the camera at its centre's depth: behind the camera, all of it is
    // clipped; at the camera, it is anywhere
    if (w <= 0.0) continue;
    if (w < 1e-6) return frame;
    // a square of half side radius·P/w in clip units, with two pixels of margin for the layer's
    // texels that overhang the frame's pixels
    const double hx = radius_m * projection(0, 0) / w * 0.5 * width + 2.0;
    const double hy = radius_m * projection(1, 1) / w * 0.5 * height + 2.0;
    const double sx = (cx / w + 1.0) * 0.5 * width, sy = (cy / w + 1.0) * 0.5 * height;
    x0 = std::min(x0, sx - hx);
    y0 = std::min(y0, sy - hy);
    x1 = std::max(x1, sx + hx);
    y1 = std::max(y1, sy + hy);
  }
  PixelRect area;
  area.x0 = static_cast<int>(std::clamp(std::floor(x0), 0.0, static_cast<double>(width)));
  area.y0 = static_cast<int>(std::clamp(std::floor(y0), 0.0, static_cast<double>(height)));
  area.x1 = static_cast<int>(std::clamp(std::ceil(x1), 0.0, static_cast<double>(width)));
  area.y1 = static_cast<int>(std::clamp(std::ceil(y1), 0.0, static_cast<double>(height)));
  return area;
}

void SceneRenderer::DrawMarks(const engine::Overlay& overlay, double marker_m) {
  // last and over everything, so a vehicle on a vertex never hides its mark: vacant vertices as
  // dots, occupied vertices and slots as rings about their vehicles, goals, fictitious targets and
  // visited vertices as small dots
  std::vector<float>& dots = discs_;
  std::vector<float>& rings = rings_;
  dots.clear();
  rings.clear();
  for (const auto& p : overlay.points) {
    const MarkLook& look = LookOf(p.style);
    AddSphere(look.ring ? rings : dots, p.position_m, look.radius_share * marker_m, look.colour,
              look.alpha);
  }
  gl_.Disable(GL_DEPTH_TEST);
  gl_.Enable(GL_BLEND);
  DrawSpheres(dots, kDisc);
  DrawSpheres(rings, kRing);
  gl_.Enable(GL_DEPTH_TEST);
}

void SceneRenderer::Draw(const engine::Snapshot& snapshot, const engine::Overlay& overlay,
                         const Camera& camera, const RenderSpec& spec, const TrailHistory* trails) {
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
  const Mat4 projection = ProjectionMatrix(camera, static_cast<double>(width) / height);
  for (unsigned program : {programs_->lines, programs_->meshes}) {
    gl_.UseProgram(program);
    SetMatrix(gl_, program, "u_view_proj", view_proj);
  }
  for (unsigned program : programs_->spheres) {
    gl_.UseProgram(program);
    SetMatrix(gl_, program, "u_view_proj", view_proj);
    SetVec3(gl_, program, "u_cam_right", cam_right);
    SetVec3(gl_, program, "u_cam_up", cam_up);
    SetVec3(gl_, program, "u_light_view", light_view);
    gl_.Uniform1f(gl_.GetUniformLocation(program, "u_proj_y"),
                  static_cast<float>(projection(1, 1)));
    gl_.Uniform1f(gl_.GetUniformLocation(program, "u_viewport_h"), static_cast<float>(height));
  }
  gl_.UseProgram(programs_->meshes);
  SetVec3(gl_, programs_->meshes, "u_light", kLightDir);

  // nothing is cut by the near or far plane (the region's edges from inside the box, too)
  gl_.Enable(GL_DEPTH_CLAMP);
  // sensing spheres and trails only for swarms where they do not fog the frame
  const bool detail = snapshot.vehicles.size() <= kMaxDetailVehicles;
  // the sensing spheres first, into their own layer: drawn into the frame later, the frame's
  // scene would be flushed half-drawn (every tile stored and loaded again)
  const bool shells = spec.show_sensing && snapshot.sensing_range_m > 0 && detail &&
                      DrawShellLayer(snapshot, view_proj, projection);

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
  const double marker_m = MarkerSize(snapshot, camera.marker_m);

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
  // the sensing spheres over the region and under everything in it: no vehicle is veiled by a
  // shell (a frame of a dense swarm would be a fog with washed-out vehicles)
  if (shells) shell_layer_->Composite();

  // opaque spheres: targets, impostor vehicles
  // (edges fade by alpha: to coverage when multisampled, else blended)
  if (msaa) {
    gl_.Enable(GL_SAMPLE_ALPHA_TO_COVERAGE);
    gl_.Disable(GL_BLEND);
  }
  std::vector<float>& solids = solids_;
  solids.clear();
  for (const auto& t : snapshot.targets) {
    if (!t.inside) continue;
    AddSphere(solids, t.position_m, 0.9 * marker_m,
              t.found ? palette::kTargetFound : palette::kTargetHidden, 1.0f);
  }
  const bool meshes = snapshot.vehicles.size() <= kMaxMeshVehicles;
  // by level of detail: the full mesh, or the coarse one for a vehicle under kCoarseBelowPx long
  std::array<std::vector<float>*, 2> mesh_instances{&mesh_instances_, &coarse_instances_};
  for (std::vector<float>* list : mesh_instances) list->clear();
  const double length_px_per_w = 2.0 * marker_m * projection(1, 1) * 0.5 * height;
  for (const auto& v : snapshot.vehicles) {
    const Rgb colour = v.alive ? palette::kVehicle : palette::kFailed;
    if (!meshes) {
      AddSphere(solids, v.pose.position_m, 0.6 * marker_m, colour, 1.0f);
      continue;
    }
    const double w = ClipRow(view_proj, 3, v.pose.position_m);
    const bool coarse = w > 0 && length_px_per_w < kCoarseBelowPx * w;
    std::vector<float>& list = *mesh_instances[coarse ? 1 : 0];
    Push(list, v.pose.position_m);
    // the turn's sines and cosines once a vehicle, not at each of its vertices
    list.insert(list.end(),
                {static_cast<float>(marker_m), static_cast<float>(std::cos(v.pose.yaw_rad)),
                 static_cast<float>(std::sin(v.pose.yaw_rad)),
                 static_cast<float>(std::cos(v.pose.pitch_rad)),
                 static_cast<float>(std::sin(v.pose.pitch_rad))});
    Push(list, colour, 1.0f);
  }
  DrawSpheres(solids, kSolid);
  if (msaa) gl_.Disable(GL_SAMPLE_ALPHA_TO_COVERAGE);
  const size_t medium_slot = spec.medium == engine::Medium::kWater ? 2 : 0;
  DrawMeshes(mesh_instances_, medium_slot);
  DrawMeshes(coarse_instances_, medium_slot + 1);

  // translucent passes: trails and links, then the marks, without depth writes
  gl_.Enable(GL_BLEND);
  gl_.DepthMask(GL_FALSE);
  std::vector<float>& faded = faded_;
  faded.clear();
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
    const std::vector<size_t>& drawn = link_selection_.Select(
        snapshot, kShortestLinks, kNearestLinks, kShortestLinks);
    // dense graphs fade so they do not veil the swarm
    const double links = std::max<double>(1.0, static_cast<double>(drawn.size()));
    const auto link_alpha = static_cast<float>(0.30 * std::min(1.0, std::sqrt(150.0 / links)));
    for (const size_t k : drawn) {
      const auto [i, j] = snapshot.links[k];
      AddLine(faded, snapshot.vehicles[i].pose.position_m, snapshot.vehicles[j].pose.position_m,
              palette::kLink, link_alpha, link_alpha);
    }
  }
  // llvmpipe draws wide lines as triangles: more than a thousand trail and link segments stay
  // one pixel wide (on the coverage demo, 1.33 px links and trails cost about a tenth of the
  // frames' time)
  DrawLines(faded, faded.size() / kLineFloats > 2000 ? 1.0f : line_px);
  if (spec.show_grid) DrawMarks(overlay, marker_m);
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
    throw std::runtime_error("render: GL error " + std::to_string(error) +
                             " while drawing a frame");
  }
}

}  // namespace swarm3d::render
