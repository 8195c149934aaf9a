// A known scene seen from straight above: pixels are probed where the vehicle, the target and
// a box edge must project (closed-form pinhole maths, not the renderer's), and background
// elsewhere.
#include "render/scene_renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "render/osmesa_context.h"
#include "render/png_writer.h"

namespace swarm3d::render {
namespace {

constexpr int kWidth = 320;
constexpr int kHeight = 240;
constexpr double kEyeZ = 35.0;

struct Rgb8 {
  int r, g, b;
};

Rgb8 At(const Image& image, int x, int y) {
  const uint8_t* p = image.Pixel(x, y);
  return {p[0], p[1], p[2]};
}

// pinhole camera at (5, 5, kEyeZ) looking down −z, image x along +x and image up along +y
void Project(const engine::Vec3& p, int& x, int& y) {
  const double f = 1.0 / std::tan(20.0 * 3.14159265358979323846 / 180.0);
  const double depth = kEyeZ - p.z;
  x = static_cast<int>(std::floor(kWidth / 2.0 + (p.x - 5.0) * f / depth * kHeight / 2.0));
  y = static_cast<int>(std::floor(kHeight / 2.0 - (p.y - 5.0) * f / depth * kHeight / 2.0));
}

bool IsBackground(Rgb8 c) {
  return std::abs(c.r - std::lround(palette::kBackground.r * 255)) <= 1 &&
         std::abs(c.g - std::lround(palette::kBackground.g * 255)) <= 1 &&
         std::abs(c.b - std::lround(palette::kBackground.b * 255)) <= 1;
}
bool IsOrange(Rgb8 c) { return c.r > 150 && c.g > 70 && c.g < 200 && c.b < 100 && c.r > c.g; }
bool IsRed(Rgb8 c) { return c.r > 120 && c.g < 90 && c.b < 90; }
bool IsGreen(Rgb8 c) { return c.g > 120 && c.r < 120 && c.b < 140; }

// true when some pixel of the 3×3 block around (x, y) passes the test
template <typename Pred>
bool Near(const Image& image, int x, int y, Pred pred) {
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      if (pred(At(image, x + dx, y + dy))) return true;
    }
  }
  return false;
}

class SceneRendererTest : public ::testing::Test {
 protected:
  SceneRendererTest() : context_(kWidth, kHeight), renderer_(context_) {
    snapshot_.region = {{0, 0, 0}, {10, 10, 10}};
    snapshot_.sensing_range_m = 2.0;
    engine::VehicleState v;
    v.pose.position_m = {3.0, 6.0, 8.0};
    snapshot_.vehicles.push_back(v);
    engine::TargetState t;
    t.position_m = {7.0, 3.0, 5.0};
    snapshot_.targets.push_back(t);
    camera_.eye_m = {5, 5, kEyeZ};
    camera_.target_m = {5, 5, 5};
    camera_.up = {0, 1, 0};
    camera_.near_m = 1.0;
    camera_.far_m = 100.0;
    spec_.width = kWidth;
    spec_.height = kHeight;
    spec_.show_sensing = false;
  }

  Image Render() {
    renderer_.Draw(snapshot_, overlay_, camera_, spec_, nullptr);
    Image image(kWidth, kHeight);
    context_.ReadRgb(image.rgb);
    return image;
  }

  OsmesaContext context_;
  SceneRenderer renderer_;
  engine::Snapshot snapshot_;
  engine::Overlay overlay_;
  Camera camera_;
  RenderSpec spec_;
};

TEST_F(SceneRendererTest, VehicleTargetAndEdgeProjectWhereExpected) {
  const Image image = Render();
  int x = 0, y = 0;
  Project(snapshot_.vehicles[0].pose.position_m, x, y);
  EXPECT_TRUE(Near(image, x, y, IsOrange)) << "vehicle at pixel " << x << "," << y;
  Project(snapshot_.targets[0].position_m, x, y);
  EXPECT_TRUE(IsRed(At(image, x, y))) << "target at pixel " << x << "," << y;
  // the top edge y = 0, z = 10, probed at x = 5
  Project({5.0, 0.0, 10.0}, x, y);
  EXPECT_TRUE(Near(image, x, y, [](Rgb8 c) { return c.r + c.g + c.b > 200 && c.b > c.r; }))
      << "box edge at pixel " << x << "," << y;
  // background: the frame's corners, and the mirror images of vehicle and target
  EXPECT_TRUE(IsBackground(At(image, 3, 3)));
  EXPECT_TRUE(IsBackground(At(image, kWidth - 4, kHeight - 4)));
  Project({7.0, 6.0, 8.0}, x, y);
  EXPECT_FALSE(Near(image, x, y, IsOrange));
  Project({3.0, 3.0, 5.0}, x, y);
  EXPECT_FALSE(Near(image, x, y, IsRed));
}

TEST_F(SceneRendererTest, MultisampledRendererDrawsTheSameScene) {
  SceneRenderer msaa(context_, true);
  EXPECT_EQ(msaa.Samples(), 4);
  msaa.Draw(snapshot_, overlay_, camera_, spec_, nullptr);
  Image image(kWidth, kHeight);
  context_.ReadRgb(image.rgb);
  int x = 0, y = 0;
  Project(snapshot_.vehicles[0].pose.position_m, x, y);
  EXPECT_TRUE(Near(image, x, y, IsOrange));
  Project(snapshot_.targets[0].position_m, x, y);
  EXPECT_TRUE(IsRed(At(image, x, y)));
  EXPECT_TRUE(IsBackground(At(image, 3, 3)));
  // the sensing spheres' layer composites into the multisampled target as into the plain one
  spec_.show_sensing = true;
  msaa.Draw(snapshot_, overlay_, camera_, spec_, nullptr);
  context_.ReadRgb(image.rgb);
  const Image plain = Render();
  Project(snapshot_.vehicles[0].pose.position_m + engine::Vec3{0.0, -1.2, 0.0}, x, y);
  EXPECT_FALSE(IsBackground(At(image, x, y)));
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(image.Pixel(x, y)[k], plain.Pixel(x, y)[k], 2) << k;
}

TEST_F(SceneRendererTest, FoundTargetTurnsGreenAndFailedVehicleGrey) {
  snapshot_.targets[0].found = true;
  snapshot_.vehicles[0].alive = false;
  const Image image = Render();
  int x = 0, y = 0;
  Project(snapshot_.targets[0].position_m, x, y);
  EXPECT_TRUE(IsGreen(At(image, x, y)));
  Project(snapshot_.vehicles[0].pose.position_m, x, y);
  EXPECT_FALSE(Near(image, x, y, IsOrange));
  EXPECT_TRUE(Near(image, x, y, [](Rgb8 c) {
    return c.r > 60 && std::abs(c.r - c.g) < 12 && std::abs(c.g - c.b) < 16;
  }));
}

TEST_F(SceneRendererTest, SensingSphereTintsAroundTheVehicle) {
  int x = 0, y = 0;
  // a point 1.2 m from the vehicle, inside its 2 m sensing sphere's outline
  Project(snapshot_.vehicles[0].pose.position_m + engine::Vec3{0.0, -1.2, 0.0}, x, y);
  EXPECT_TRUE(IsBackground(At(Render(), x, y)));
  spec_.show_sensing = true;
  const Rgb8 tinted = At(Render(), x, y);
  EXPECT_FALSE(IsBackground(tinted));
  EXPECT_GT(tinted.b, tinted.r);
}

TEST_F(SceneRendererTest, SensingSphereReachesItsOutlineOnEverySideAndVeilsNoVehicle) {
  const engine::Vec3 centre = snapshot_.vehicles[0].pose.position_m;
  int vx = 0, vy = 0;
  Project(centre, vx, vy);
  const Rgb8 bare = At(Render(), vx, vy);
  spec_.show_sensing = true;
  const Image image = Render();
  // drawn at half size, then over the frame: tinted out to the outline in every direction
  // (the layer's rectangle covers the whole sphere), background beyond it
  for (const engine::Vec3& d : {engine::Vec3{1, 0, 0}, engine::Vec3{-1, 0, 0},
                                engine::Vec3{0, 1, 0}, engine::Vec3{0, -1, 0}}) {
    int x = 0, y = 0;
    Project(centre + d * 1.8, x, y);
    EXPECT_FALSE(IsBackground(At(image, x, y))) << d.x << " " << d.y;
    Project(centre + d * 2.4, x, y);
    EXPECT_TRUE(IsBackground(At(image, x, y))) << d.x << " " << d.y;
  }
  // the vehicle is drawn over the spheres, in its own colour
  const Rgb8 seen = At(image, vx, vy);
  EXPECT_TRUE(IsOrange(seen));
  EXPECT_EQ(seen.r, bare.r);
  EXPECT_EQ(seen.g, bare.g);
  EXPECT_EQ(seen.b, bare.b);
}

bool IsTeal(Rgb8 c) { return c.g > 150 && c.b > 140 && c.r < 110; }

// pixels within radius_px of (x, y) that pass the test
template <typename Pred>
int CountAround(const Image& image, int x, int y, int radius_px, Pred pred) {
  int count = 0;
  for (int dy = -radius_px; dy <= radius_px; ++dy) {
    for (int dx = -radius_px; dx <= radius_px; ++dx) {
      if (dx * dx + dy * dy <= radius_px * radius_px && pred(At(image, x + dx, y + dy))) ++count;
    }
  }
  return count;
}

TEST_F(SceneRendererTest, GridVerticesDrawnAsDotsAndRingsOnlyWhenShown) {
  overlay_.points.push_back({{2.0, 2.0, 5.0}, engine::OverlayPoint::Style::kVacant});
  overlay_.points.push_back({{8.0, 8.0, 5.0}, engine::OverlayPoint::Style::kOccupied});
  int xv = 0, yv = 0, xo = 0, yo = 0;
  Project(overlay_.points[0].position_m, xv, yv);
  Project(overlay_.points[1].position_m, xo, yo);
  const Image shown = Render();
  const Rgb8 vacant = At(shown, xv, yv);
  EXPECT_FALSE(IsBackground(vacant));
  EXPECT_FALSE(IsTeal(vacant));
  // an occupied vertex is a teal ring: hollow in the middle, teal around it
  EXPECT_TRUE(IsBackground(At(shown, xo, yo)));
  EXPECT_GT(CountAround(shown, xo, yo, 6, IsTeal), 10);
  spec_.show_grid = false;
  const Image hidden = Render();
  EXPECT_TRUE(IsBackground(At(hidden, xv, yv)));
  EXPECT_EQ(CountAround(hidden, xo, yo, 6, IsTeal), 0);
}

TEST_F(SceneRendererTest, OccupiedVertexStaysVisibleWithAVehicleOnIt) {
  // the vehicle sits on the vertex, between it and the camera: the ring is still drawn round it
  const engine::Vec3 vertex = snapshot_.vehicles[0].pose.position_m - engine::Vec3{0, 0, 0.3};
  overlay_.points.push_back({vertex, engine::OverlayPoint::Style::kOccupied});
  int x = 0, y = 0;
  Project(vertex, x, y);
  const Image image = Render();
  EXPECT_GT(CountAround(image, x, y, 3, IsOrange), 0);  // the vehicle in the middle
  EXPECT_GT(CountAround(image, x, y, 8, IsTeal), 10);   // the ring about it
}

TEST_F(SceneRendererTest, RegionEdgesDrawnWholeFromInsideTheBoxNearAnEdge) {
  // nothing but the region, seen from just inside one of its top edges, and from far outside
  // through a follow camera framing a speck of a swarm in a 2 km region (where the near and
  // far planes used to cut the box)
  snapshot_.vehicles.clear();
  snapshot_.targets.clear();
  spec_.show_grid = false;
  struct View {
    const char* name;
    engine::Box region;
    Camera camera;
  };
  std::vector<View> views;
  View inside{"inside", {{0, 0, 0}, {10, 10, 10}}, {}};
  inside.camera.eye_m = {0.4, 0.3, 9.6};
  inside.camera.target_m = {6, 7, 4};
  FitClipPlanes(inside.camera, inside.region, {}, 0.0);
  views.push_back(inside);
  View far{"follow", {{-1000, -1000, -300}, {1000, 1000, 300}}, {}};
  engine::Snapshot speck;
  speck.region = far.region;
  speck.vehicles.resize(4);
  // near the top corner the view looks toward, so three edges run from beside the swarm
  for (int i = 0; i < 4; ++i) {
    speck.vehicles[i].pose.position_m = {-980.0 + 50.0 * i, 900.0 + 40.0 * (i % 2),
                                         280.0 - 20.0 * i};
  }
  RenderSpec follow = spec_;
  follow.camera = RenderSpec::Camera::kFollow;
  far.camera = FrameCamera(follow, speck);
  views.push_back(far);

  const Vec3 lit{palette::kBoxEdge.r * 255.0, palette::kBoxEdge.g * 255.0,
                 palette::kBoxEdge.b * 255.0};
  auto is_edge = [&lit](Rgb8 c) { return c.b > 0.6 * lit.z && c.r > 0.5 * lit.x; };
  for (const View& view : views) {
    SCOPED_TRACE(view.name);
    snapshot_.region = view.region;
    camera_ = view.camera;
    const Image image = Render();
    const engine::Box& b = view.region;
    const Vec3 forward = engine::Normalized(camera_.target_m - camera_.eye_m);
    int seen = 0, missed = 0, edges_seen = 0;
    for (int axis = 0; axis < 3; ++axis) {
      for (int corner = 0; corner < 4; ++corner) {
        bool edge_seen = false;
        for (int k = 0; k <= 400; ++k) {
          double c[3];
          const int u = (axis + 1) % 3, w = (axis + 2) % 3;
          c[u] = (corner & 1) ? b.max[u] : b.min[u];
          c[w] = (corner & 2) ? b.max[w] : b.min[w];
          c[axis] = b.min[axis] + (b.max[axis] - b.min[axis]) * k / 400.0;
          const Vec3 p{c[0], c[1], c[2]};
          if (engine::Dot(p - camera_.eye_m, forward) < 0.05) continue;  // behind the eye
          double x = 0, y = 0;
          if (!ProjectToPixel(camera_, kWidth, kHeight, p, x, y)) continue;
          if (x < 3 || y < 3 || x > kWidth - 4 || y > kHeight - 4) continue;
          if (Near(image, static_cast<int>(x), static_cast<int>(y), is_edge)) {
            ++seen;
            edge_seen = true;
          } else {
            ++missed;
          }
        }
        edges_seen += edge_seen ? 1 : 0;
      }
    }
    EXPECT_GE(edges_seen, 3);
    EXPECT_GT(seen, 150);
    EXPECT_EQ(missed, 0);
  }
}

TEST_F(SceneRendererTest, LinksDrawnUpToTheirCap) {
  // a second vehicle and the link between them, repeated: its midpoint is lit while the links
  // fit under the cap, and left dark beyond it
  engine::VehicleState other;
  other.pose.position_m = {8.0, 7.0, 8.0};
  snapshot_.vehicles.push_back(other);
  int x = 0, y = 0;
  Project({5.5, 6.5, 8.0}, x, y);
  // the link colour, saturated by the overlap (the faint floor grid stays far darker)
  auto lit = [](Rgb8 c) { return c.b > 150 && c.b > c.r; };
  snapshot_.links.assign(SceneRenderer::kMaxLinks, {0, 1});
  EXPECT_TRUE(Near(Render(), x, y, lit));
  spec_.show_links = false;
  EXPECT_FALSE(Near(Render(), x, y, lit));
  spec_.show_links = true;
  snapshot_.links.push_back({0, 1});
  EXPECT_FALSE(Near(Render(), x, y, lit));
}

TEST_F(SceneRendererTest, ADenseGraphDrawsEachVehiclesNearestLinks) {
  // vehicles 0–1 a short link; 2–3 a long one across the floor, each of 2 and 3 with
  // kNearestLinks shorter links of its own to vehicles beside it
  engine::VehicleState v;
  v.pose.position_m = {8.0, 7.0, 8.0};
  snapshot_.vehicles.push_back(v);
  v.pose.position_m = {0.5, 1.5, 1.0};
  snapshot_.vehicles.push_back(v);
  v.pose.position_m = {9.5, 1.5, 1.0};
  snapshot_.vehicles.push_back(v);
  snapshot_.links = {{0, 1}, {2, 3}};
  for (uint32_t end : {2u, 3u}) {
    for (size_t k = 0; k < SceneRenderer::kNearestLinks; ++k) {
      v.pose.position_m = snapshot_.vehicles[end].pose.position_m +
                          engine::Vec3{0.0, 0.15 * static_cast<double>(k + 1), 0.0};
      snapshot_.links.emplace_back(end, static_cast<uint32_t>(snapshot_.vehicles.size()));
      snapshot_.vehicles.push_back(v);
    }
  }
  int sx = 0, sy = 0, lx = 0, ly = 0;
  Project({5.5, 6.5, 8.0}, sx, sy);
  Project({5.5, 1.5, 1.0}, lx, ly);  // between the floor grid's lines
  // one link fades to a few percent: anything but the background is the link
  auto lit = [](Rgb8 c) { return !IsBackground(c); };
  // a sparse graph is drawn whole
  const Image all = Render();
  EXPECT_TRUE(Near(all, sx, sy, lit));
  EXPECT_TRUE(Near(all, lx, ly, lit));
  // past the limit, 2–3 is neither end's nearest: dropped; 0–1 stays (vehicle 0's nearest)
  snapshot_.links.insert(snapshot_.links.end(), SceneRenderer::kShortestLinks, {0, 1});
  const Image nearest = Render();
  EXPECT_TRUE(Near(nearest, sx, sy, lit));
  EXPECT_FALSE(Near(nearest, lx, ly, lit));
  // without 3's own short links, 2–3 is 3's nearest and stays, though two thousand links of the
  // graph are shorter (the edge of a swarm keeps its links)
  std::erase_if(snapshot_.links, [](const auto& link) { return link.first == 3; });
  EXPECT_TRUE(Near(Render(), lx, ly, lit));
}

TEST_F(SceneRendererTest, ThousandsOfVehiclesUseImpostorsAtTheSamePlaces) {
  // the extra vehicles sit far below the probed one, on the floor
  for (size_t i = 0; i < SceneRenderer::kMaxMeshVehicles; ++i) {
    engine::VehicleState v;
    v.id.value = static_cast<uint32_t>(i + 1);
    v.pose.position_m = {0.5 + 0.006 * static_cast<double>(i), 9.5, 0.5};
    snapshot_.vehicles.push_back(v);
  }
  const Image image = Render();
  int x = 0, y = 0;
  Project(snapshot_.vehicles[0].pose.position_m, x, y);
  EXPECT_TRUE(Near(image, x, y, IsOrange));
}

// with a stand-in mesh that lies only ahead of the vehicle (x in [0, 1]), the drawn pixels sit
// on the side the heading points to: eq. 2, positive pitch is nose down
struct Centroid {
  double x = 0, y = 0;
  int count = 0;
};

Centroid OrangeCentroid(const Image& image) {
  Centroid c;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (!IsOrange(At(image, x, y))) continue;
      c.x += x;
      c.y += y;
      ++c.count;
    }
  }
  if (c.count > 0) {
    c.x /= c.count;
    c.y /= c.count;
  }
  return c;
}

// a renderer whose UAV and AUV are both the mesh obj (OBJ text), read from an assets folder of
// its own (name)
std::unique_ptr<SceneRenderer> RendererWithMesh(OsmesaContext& context, const std::string& name,
                                                const std::string& obj) {
  const auto dir = std::filesystem::temp_directory_path() / name;
  std::filesystem::create_directories(dir);
  for (const char* file : {"uav.obj", "auv.obj"}) std::ofstream(dir / file) << obj;
  EXPECT_EQ(setenv("SWARM3D_ASSETS", dir.c_str(), 1), 0);
  auto renderer = std::make_unique<SceneRenderer>(context);
  unsetenv("SWARM3D_ASSETS");
  return renderer;
}

TEST(SceneRendererHeadingTest, MeshPointsAlongYawAndPitch) {
  OsmesaContext context(kWidth, kHeight);
  const auto made =
      RendererWithMesh(context, "swarm3d_heading_assets",
                       "v 0 -0.3 -0.3\nv 1 -0.3 -0.3\nv 1 0.3 -0.3\nv 0 0.3 -0.3\n"
                       "v 0 -0.3 0.3\nv 1 -0.3 0.3\nv 1 0.3 0.3\nv 0 0.3 0.3\n"
                       "f 1 2 3 4\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n");
  SceneRenderer& renderer = *made;
  engine::Snapshot snapshot;
  snapshot.region = {{0, 0, 0}, {10, 10, 10}};
  snapshot.vehicles.resize(1);
  snapshot.vehicles[0].pose.position_m = {5, 5, 5};
  RenderSpec spec;
  spec.show_sensing = false;
  spec.show_grid = false;
  Camera side;  // looking along +y: image right is +x, image up is +z
  side.eye_m = {5, -7, 5};
  side.target_m = {5, 5, 5};
  side.near_m = 1.0;
  side.far_m = 100.0;
  auto render = [&](double yaw_rad, double pitch_rad, const Camera& camera) {
    snapshot.vehicles[0].pose.yaw_rad = yaw_rad;
    snapshot.vehicles[0].pose.pitch_rad = pitch_rad;
    renderer.Draw(snapshot, {}, camera, spec, nullptr);
    Image image(kWidth, kHeight);
    context.ReadRgb(image.rgb);
    return OrangeCentroid(image);
  };
  double cx = 0, cy = 0;
  ASSERT_TRUE(ProjectToPixel(side, kWidth, kHeight, {5, 5, 5}, cx, cy));
  const Centroid level = render(0.0, 0.0, side);
  ASSERT_GT(level.count, 20);
  EXPECT_GT(level.x, cx + 3);
  EXPECT_NEAR(level.y, cy, 1.5);
  const Centroid down = render(0.0, 1.0, side);  // nose down: below the centre in the image
  ASSERT_GT(down.count, 20);
  EXPECT_GT(down.y, cy + 3);
  const Centroid up = render(0.0, -1.0, side);
  EXPECT_LT(up.y, cy - 3);
  Camera above = side;  // looking down: image up is +y
  above.eye_m = {5, 5, 17};
  above.up = {0, 1, 0};
  ASSERT_TRUE(ProjectToPixel(above, kWidth, kHeight, {5, 5, 5}, cx, cy));
  const Centroid north = render(1.5707963267948966, 0.0, above);  // yaw 90°: along +y
  ASSERT_GT(north.count, 20);
  EXPECT_LT(north.y, cy - 3);
  EXPECT_NEAR(north.x, cx, 1.5);
}

TEST(SceneRendererDetailTest, SmallVehiclesUseTheCoarseMesh) {
  // a mesh whose coarse copy loses a part: a 3×3 square and, beside it, a small flag that falls
  // into one of the 8 cubes a side (model units; the model is scaled by the marker size)
  OsmesaContext context(kWidth, kHeight);
  const auto made = RendererWithMesh(context, "swarm3d_detail_assets",
                                     "v 0 0 0\nv 3 0 0\nv 3 3 0\nv 0 3 0\n"
                                     "v 3.55 0.05 0\nv 3.95 0.05 0\nv 3.75 0.45 0\n"
                                     "f 1 2 3 4\nf 5 6 7\n");
  SceneRenderer& renderer = *made;
  engine::Snapshot snapshot;
  snapshot.region = {{0, 0, 0}, {100, 100, 100}};
  snapshot.vehicles.resize(1);
  const engine::Vec3 centre{50, 50, 50};
  snapshot.vehicles[0].pose.position_m = centre;
  RenderSpec spec;
  spec.show_sensing = spec.show_grid = spec.show_links = spec.show_trails = false;
  // seen from above at height h: the flag (model (3.75, 0.25, 0)) shows only in the full mesh,
  // the square's middle in both. A vehicle is 2 model units long: 2·marker_m = 1 m, about
  // 66 px from 5 m and 16 px from 20 m (SceneRenderer::kCoarseBelowPx is 40)
  auto render = [&](double h, const engine::Vec3& model_point) {
    Camera above;
    above.eye_m = centre + engine::Vec3{0, 0, h};
    above.target_m = centre;
    above.up = {0, 1, 0};
    above.near_m = 0.5;
    above.far_m = 200.0;
    above.marker_m = 0.5;
    renderer.Draw(snapshot, {}, above, spec, nullptr);
    Image image(kWidth, kHeight);
    context.ReadRgb(image.rgb);
    double x = 0, y = 0;
    EXPECT_TRUE(ProjectToPixel(above, kWidth, kHeight, centre + model_point * 0.5, x, y));
    return Near(image, static_cast<int>(x), static_cast<int>(y), IsOrange);
  };
  const engine::Vec3 flag{3.75, 0.18, 0}, square{1.5, 1.5, 0};
  EXPECT_TRUE(render(5.0, flag));
  EXPECT_TRUE(render(5.0, square));
  EXPECT_FALSE(render(20.0, flag));
  EXPECT_TRUE(render(20.0, square));
}

TEST(TrailHistoryTest, KeepsTheLastPointsOfEachTrail) {
  TrailHistory trails;
  engine::Snapshot s;
  s.vehicles.resize(2);
  engine::TargetState moving;
  moving.kind = engine::TargetKind::kMoving;
  s.targets = {engine::TargetState{}, moving};
  for (int k = 0; k < 5; ++k) {
    s.vehicles[0].pose.position_m = {static_cast<double>(k), 0, 0};
    trails.Record(s, 3);
  }
  ASSERT_EQ(trails.Vehicles().size(), 2u);
  ASSERT_EQ(trails.Vehicles()[0].size(), 3u);
  EXPECT_EQ(trails.Vehicles()[0].front().x, 2.0);
  EXPECT_EQ(trails.Vehicles()[0].back().x, 4.0);
  EXPECT_TRUE(trails.Targets()[0].empty());
  EXPECT_EQ(trails.Targets()[1].size(), 3u);
}

TEST(LegendTest, NamesOnlyWhatIsShown) {
  engine::Snapshot s;
  s.vehicles.resize(1);
  RenderSpec spec;
  spec.medium = engine::Medium::kWater;
  engine::Overlay overlay;
  auto legend = Legend(s, overlay, spec);
  ASSERT_EQ(legend.size(), 1u);
  EXPECT_EQ(legend[0].label, "AUV");
  s.targets.resize(1);
  s.targets[0].found = true;
  overlay.points.push_back({{0, 0, 0}, engine::OverlayPoint::Style::kSlot});
  legend = Legend(s, overlay, spec);
  ASSERT_EQ(legend.size(), 3u);
  EXPECT_EQ(legend[1].label, "target found");
  EXPECT_EQ(legend[2].label, "formation slot");
}

TEST(LegendTest, TheAlgorithmAndTheProfileNameTheEntries) {
  engine::Snapshot s;
  s.vehicles.resize(2);
  s.targets.resize(2);
  s.targets[1].found = true;
  RenderSpec spec;
  spec.vehicle_label = "fixed_wing";
  engine::Overlay overlay;
  overlay.points.push_back({{0, 0, 0}, engine::OverlayPoint::Style::kVacant});
  overlay.points.push_back({{1, 0, 0}, engine::OverlayPoint::Style::kVisited});
  overlay.points.push_back({{2, 0, 0}, engine::OverlayPoint::Style::kFictitious});
  overlay.Label(engine::OverlayPoint::Style::kVacant, "vertex not visited");
  const auto legend = Legend(s, overlay, spec);
  std::vector<std::string> labels;
  for (const auto& entry : legend) labels.push_back(entry.label);
  // in style order; a style the algorithm does not name keeps its generic name
  EXPECT_EQ(labels, (std::vector<std::string>{"fixed wing UAV", "target not found", "target found",
                                              "vertex not visited", "fictitious target",
                                              "vertex visited"}));
  EXPECT_EQ(legend[5].colour.g, palette::kOccupied.g);
}

}  // namespace
}  // namespace swarm3d::render
