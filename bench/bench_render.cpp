// Milliseconds per 1280×720 frame for 100, 1 000 and 10 000 vehicles and for the coverage
// demo's scene: drawing (scene + GL finish + readback), the text overlay, and PNG encoding
// measured apart. llvmpipe renders on
// its own threads, so each case also reports cpu_ms: the process's CPU time (all threads) per
// frame, which a busy machine distorts less than the wall time.
#include <benchmark/benchmark.h>
#include <png.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <vector>

#include "engine/rng.h"
#include "render/camera.h"
#include "render/osmesa_context.h"
#include "render/overlay.h"
#include "render/png_writer.h"
#include "render/scene_renderer.h"

namespace {

using namespace swarm3d;

constexpr int kWidth = 1280;
constexpr int kHeight = 720;
constexpr int kTrailPoints = 20;

// n vehicles uniform in a cube of side region_m, linked when within comm_m, with trails and a
// grid of 512 vertices, half occupied
struct Scene {
  engine::Snapshot snapshot;
  engine::Overlay overlay;
  render::TrailHistory trails;
  render::RenderSpec spec;
};

Scene MakeScene(int n, double region_m = 100, double sensing_m = 8, double comm_m = 6) {
  Scene scene;
  engine::Snapshot& s = scene.snapshot;
  s.region = {{0, 0, 0}, {region_m, region_m, region_m}};
  s.sensing_range_m = sensing_m;
  engine::Rng rng(7);
  const double margin_m = 0.05 * region_m;
  for (int i = 0; i < n; ++i) {
    engine::VehicleState v;
    v.id.value = static_cast<uint32_t>(i);
    v.pose.position_m = {rng.Uniform(margin_m, region_m - margin_m),
                         rng.Uniform(margin_m, region_m - margin_m),
                         rng.Uniform(margin_m, region_m - margin_m)};
    v.pose.yaw_rad = rng.Uniform(-3.1, 3.1);
    s.vehicles.push_back(v);
  }
  // links: pairs within the comm range, found through a grid of cells one range wide
  s.comm_range_m = comm_m;
  const int cells_per_side = static_cast<int>(std::ceil(region_m / comm_m)) + 1;
  std::vector<std::vector<uint32_t>> cells(
      static_cast<size_t>(cells_per_side * cells_per_side * cells_per_side));
  auto cell_of = [&](const engine::Vec3& p, int d) {
    return std::clamp(static_cast<int>(p[d] / s.comm_range_m), 0, cells_per_side - 1);
  };
  for (const auto& v : s.vehicles) {
    const engine::Vec3& p = v.pose.position_m;
    cells[static_cast<size_t>((cell_of(p, 0) * cells_per_side + cell_of(p, 1)) * cells_per_side +
                              cell_of(p, 2))]
        .push_back(v.id.value);
  }
  for (const auto& v : s.vehicles) {
    const engine::Vec3& p = v.pose.position_m;
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dz = -1; dz <= 1; ++dz) {
          const int cx = cell_of(p, 0) + dx, cy = cell_of(p, 1) + dy, cz = cell_of(p, 2) + dz;
          if (cx < 0 || cy < 0 || cz < 0 || cx >= cells_per_side || cy >= cells_per_side ||
              cz >= cells_per_side)
            continue;
          for (uint32_t j :
               cells[static_cast<size_t>((cx * cells_per_side + cy) * cells_per_side + cz)]) {
            if (j > v.id.value &&
                engine::Distance(p, s.vehicles[j].pose.position_m) < s.comm_range_m) {
              s.links.emplace_back(v.id.value, j);
            }
          }
        }
      }
    }
  }
  std::sort(s.links.begin(), s.links.end());
  for (int i = 0; i < 10; ++i) {
    engine::TargetState t;
    t.id.value = static_cast<uint32_t>(i);
    t.position_m = {rng.Uniform(0, region_m), rng.Uniform(0, region_m), rng.Uniform(0, region_m)};
    t.found = i % 2 == 0;
    s.targets.push_back(t);
  }
  for (int x = 0; x < 8; ++x) {
    for (int y = 0; y < 8; ++y) {
      for (int z = 0; z < 8; ++z) {
        const double step_m = region_m / 8;
        scene.overlay.points.push_back(
            {{step_m * (x + 0.5), step_m * (y + 0.5), step_m * (z + 0.5)},
             (x + y + z) % 2 == 0 ? engine::OverlayPoint::Style::kOccupied
                                  : engine::OverlayPoint::Style::kVacant});
      }
    }
  }
  // trails: the vehicles drifting along their headings
  engine::Snapshot moving = s;
  for (int k = 0; k < kTrailPoints; ++k) {
    for (auto& v : moving.vehicles) v.pose.position_m += engine::Centreline(v.pose) * 0.5;
    scene.trails.Record(moving, kTrailPoints);
  }
  s = moving;
  scene.spec.width = kWidth;
  scene.spec.height = kHeight;
  return scene;
}

render::OsmesaContext& Context() {
  static render::OsmesaContext context(kWidth, kHeight);
  return context;
}

render::SceneRenderer& Renderer(bool multisample) {
  static render::SceneRenderer single(Context(), false);
  static render::SceneRenderer msaa(Context(), true);
  return multisample ? msaa : single;
}

// process CPU time of all threads, in milliseconds
double ProcessCpuMs() { return 1000.0 * static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

void ReportCpu(benchmark::State& state, double start_ms) {
  state.counters["cpu_ms"] = (ProcessCpuMs() - start_ms) / static_cast<double>(state.iterations());
}

render::Image RenderFrame(const Scene& scene, bool multisample = false) {
  const render::Camera camera = render::FrameCamera(scene.spec, scene.snapshot);
  Renderer(multisample).Draw(scene.snapshot, scene.overlay, camera, scene.spec, &scene.trails);
  render::Image image;
  image.width = kWidth;
  image.height = kHeight;
  Context().ReadRgb(image.rgb);
  return image;
}

void BM_Draw(benchmark::State& state) {
  const Scene scene = MakeScene(static_cast<int>(state.range(0)));
  const double start_ms = ProcessCpuMs();
  for (auto _ : state) {
    render::Image image = RenderFrame(scene);
    benchmark::DoNotOptimize(image.rgb.data());
  }
  ReportCpu(state, start_ms);
  state.counters["links"] = static_cast<double>(scene.snapshot.links.size());
}
BENCHMARK(BM_Draw)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

// a frame with nothing in its region: the fixed cost of clearing, drawing the box and reading
// the pixels back
void BM_DrawEmpty(benchmark::State& state) {
  Scene scene = MakeScene(0, 66);
  const double start_ms = ProcessCpuMs();
  for (auto _ : state) {
    render::Image image = RenderFrame(scene);
    benchmark::DoNotOptimize(image.rgb.data());
  }
  ReportCpu(state, start_ms);
}
BENCHMARK(BM_DrawEmpty)->Unit(benchmark::kMillisecond);

// the same with 4× multisampling, an option of the renderer for mesh scenes
void BM_DrawMultisampled(benchmark::State& state) {
  const Scene scene = MakeScene(static_cast<int>(state.range(0)));
  const double start_ms = ProcessCpuMs();
  for (auto _ : state) {
    render::Image image = RenderFrame(scene, true);
    benchmark::DoNotOptimize(image.rgb.data());
  }
  ReportCpu(state, start_ms);
}
BENCHMARK(BM_DrawMultisampled)->Arg(100)->Unit(benchmark::kMillisecond);

// the vehicles alone (no sensing spheres, trails, links or grid): the instancing cost
void BM_DrawVehiclesOnly(benchmark::State& state) {
  Scene scene = MakeScene(static_cast<int>(state.range(0)));
  scene.spec.show_sensing = scene.spec.show_trails = false;
  scene.spec.show_links = scene.spec.show_grid = false;
  const double start_ms = ProcessCpuMs();
  for (auto _ : state) {
    render::Image image = RenderFrame(scene);
    benchmark::DoNotOptimize(image.rgb.data());
  }
  ReportCpu(state, start_ms);
}
BENCHMARK(BM_DrawVehiclesOnly)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

// the coverage demo's frame: 120 meshes in a 66 m cube, 10 m sensing spheres and 40 m links
// (thousands of long links); the argument turns off one layer (0 none, 1 sensing, 2 links,
// 3 trails) to show what each costs
void BM_DrawCoverageScene(benchmark::State& state) {
  Scene scene = MakeScene(120, 66, 10, 40);
  if (state.range(0) == 1) scene.spec.show_sensing = false;
  if (state.range(0) == 2) scene.spec.show_links = false;
  if (state.range(0) == 3) scene.spec.show_trails = false;
  const double start_ms = ProcessCpuMs();
  for (auto _ : state) {
    render::Image image = RenderFrame(scene);
    benchmark::DoNotOptimize(image.rgb.data());
  }
  ReportCpu(state, start_ms);
  state.counters["links"] = static_cast<double>(scene.snapshot.links.size());
}
BENCHMARK(BM_DrawCoverageScene)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

void BM_Hud(benchmark::State& state) {
  const Scene scene = MakeScene(100);
  const render::Image frame = RenderFrame(scene);
  render::TextOverlay title(render::kDefaultFontPath, 23);
  render::TextOverlay body(render::kDefaultFontPath, 17);
  for (auto _ : state) {
    render::Image image = frame;
    render::DrawHud(image, title, body, "coverage_to",
                    {"round 12  ·  t = 34.50 s", "occupancy 87.0 %"},
                    render::Legend(scene.snapshot, scene.overlay, scene.spec));
    benchmark::DoNotOptimize(image.rgb.data());
  }
}
BENCHMARK(BM_Hud)->Unit(benchmark::kMillisecond);

void BM_EncodePng(benchmark::State& state) {
  const render::Image frame = RenderFrame(MakeScene(static_cast<int>(state.range(0))));
  const std::string path =
      (std::filesystem::temp_directory_path() / "swarm3d_bench_render.png").string();
  const double start_ms = ProcessCpuMs();
  for (auto _ : state) render::WritePng(path, frame);
  ReportCpu(state, start_ms);
  state.counters["bytes"] = static_cast<double>(std::filesystem::file_size(path));
  std::filesystem::remove(path);
}
BENCHMARK(BM_EncodePng)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

// libpng's fast mode (zlib level 3, no filter): what frames were written with before libdeflate
void WriteLibpngFast(const std::string& path, const render::Image& image) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGB;
  png.flags = PNG_IMAGE_FLAG_FAST;
  png_image_write_to_file(&png, path.c_str(), 0, image.rgb.data(), 0, nullptr);
  png_image_free(&png);
}

// a real frame of the coverage demo (the README's), encoded by libpng's fast mode (0) and by
// libdeflate at level/filter: 1 L1 sub, 2 L1 none (the default), 3 L1 up, 4 L2 sub, 5 L4 sub,
// 6 L6 sub; bytes is the file's size
void BM_EncodeCoverageFrame(benchmark::State& state) {
  const render::Image frame = render::ReadPng(SWARM3D_SOURCE_DIR "/docs/coverage_frame.png");
  const std::string path =
      (std::filesystem::temp_directory_path() / "swarm3d_bench_encode.png").string();
  const int variant = static_cast<int>(state.range(0));
  static constexpr render::PngOptions kOptions[] = {
      {1, render::PngOptions::kNone}, {1, render::PngOptions::kSub}, {1, render::PngOptions::kNone},
      {1, render::PngOptions::kUp},   {2, render::PngOptions::kSub}, {4, render::PngOptions::kSub},
      {6, render::PngOptions::kSub}};
  const double start_ms = ProcessCpuMs();
  for (auto _ : state) {
    if (variant == 0) {
      WriteLibpngFast(path, frame);
    } else {
      render::WritePng(path, frame, kOptions[variant]);
    }
  }
  ReportCpu(state, start_ms);
  state.counters["bytes"] = static_cast<double>(std::filesystem::file_size(path));
  std::filesystem::remove(path);
}
BENCHMARK(BM_EncodeCoverageFrame)->DenseRange(0, 6)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
