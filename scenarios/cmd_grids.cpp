// `swarm3d grids`: the four space-filling grids over a region side by side (thesis Table comp1):
// vertices, ratio to the truncated octahedron, volumetric quotient, R_c/R_s a network needs.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "controllers/coverage.h"
#include "controllers/lattice.h"
#include "scenarios/commands.h"

namespace swarm3d::scenarios {
namespace {

int Usage(const char* message) {
  std::fprintf(stderr,
               "swarm3d grids: %s\n"
               "usage: swarm3d grids --region LX,LY,LZ --rs R [--set inside|covering] "
               "[--offsets K] [--format table|json]\n",
               message);
  return 2;
}

bool ParsePositive(const std::string& text, double& value) {
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end != text.c_str() && *end == '\0' && value > 0.0;
}

bool ParseRegion(const std::string& text, engine::Vec3& size) {
  double v[3];
  size_t start = 0;
  for (int i = 0; i < 3; ++i) {
    const size_t comma = text.find(',', start);
    if ((i < 2) != (comma != std::string::npos)) return false;
    if (!ParsePositive(text.substr(start, comma == std::string::npos ? comma : comma - start),
                       v[i])) {
      return false;
    }
    start = comma + 1;
  }
  size = {v[0], v[1], v[2]};
  return true;
}

}  // namespace

int CmdGrids(int argc, char** argv) {
  engine::Vec3 size;
  double rs = 0.0;
  bool have_region = false, have_rs = false, json = false;
  uint32_t offsets = 0;
  controllers::VertexSet set = controllers::VertexSet::kInside;
  for (int i = 0; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::printf(
          "usage: swarm3d grids --region LX,LY,LZ --rs R [--set inside|covering] "
          "[--offsets K] [--format table|json]\n"
          "the four space-filling grids over an LX x LY x LZ region with sensing range R:\n"
          "vertices, ratio to truncated octahedral, volumetric quotient, R_c/R_s needed;\n"
          "--offsets K also gives the vertices' mean and spread, and the mean ratio to the\n"
          "truncated octahedron, over K grid origins drawn at random in the region (as runs\n"
          "see the grid: the agreed seed lands anywhere within a cell)\n");
      return 0;
    }
    if (i + 1 >= argc) return Usage(("missing value after " + std::string(arg)).c_str());
    const std::string value = argv[++i];
    if (arg == "--region") {
      if (!ParseRegion(value, size)) return Usage("--region wants three positive sizes LX,LY,LZ");
      have_region = true;
    } else if (arg == "--rs") {
      if (!ParsePositive(value, rs)) return Usage("--rs wants a positive sensing range");
      have_rs = true;
    } else if (arg == "--set") {
      if (!controllers::ParseVertexSet(value, set)) return Usage("--set is inside or covering");
    } else if (arg == "--offsets") {
      char* end = nullptr;
      const unsigned long k = std::strtoul(value.c_str(), &end, 10);
      if (end == value.c_str() || *end != '\0' || value[0] == '-' || k < 1 || k > 1000000) {
        return Usage("--offsets wants a whole number from 1 to 1000000");
      }
      offsets = static_cast<uint32_t>(k);
    } else if (arg == "--format") {
      if (value != "table" && value != "json") return Usage("--format is table or json");
      json = value == "json";
    } else {
      return Usage(("unknown option " + std::string(arg)).c_str());
    }
  }
  if (!have_region || !have_rs) return Usage("--region and --rs are required");

  const engine::Box region{{0, 0, 0}, size};
  const std::vector<controllers::GridTableRow> rows =
      controllers::CompareGrids(region, rs, set, offsets);
  const char* set_name = set == controllers::VertexSet::kInside ? "inside" : "covering";
  if (json) {
    std::printf("{\"region_m\": [%g, %g, %g], \"rs_m\": %g, \"set\": \"%s\", \"grids\": [", size.x,
                size.y, size.z, rs, set_name);
    for (size_t i = 0; i < rows.size(); ++i) {
      const auto& r = rows[i];
      std::printf(
          "%s\n  {\"grid\": \"%s\", \"vertices\": %llu, \"ratio_to_truncated_octahedron\": %.4f, "
          "\"volumetric_quotient\": %.4f, \"required_rc_over_rs\": %.4f",
          i == 0 ? "" : ",", std::string(controllers::GridName(r.kind)).c_str(),
          static_cast<unsigned long long>(r.vertices), r.ratio_to_truncated_octahedron,
          r.volumetric_quotient, r.required_comm_ratio);
      if (offsets > 0) {
        std::printf(
            ", \"offsets\": %u, \"vertices_mean\": %.4f, \"vertices_sd\": %.4f, "
            "\"ratio_mean\": %.4f",
            offsets, r.vertices_mean, r.vertices_sd, r.ratio_mean);
      }
      std::printf("}");
    }
    std::printf("\n]}\n");
    return 0;
  }
  std::printf("region %g x %g x %g m, R_s %g m, set %s (each grid has a vertex at the centre)\n",
              size.x, size.y, size.z, rs, set_name);
  std::printf("%-22s %9s %8s %10s %10s", "grid", "vertices", "vs TO", "quotient", "Rc/Rs >=");
  if (offsets > 0)
    std::printf("   over %u random offsets: vertices mean ± sd, vs TO mean", offsets);
  std::printf("\n");
  for (const auto& r : rows) {
    std::printf("%-22s %9llu %8.3f %10.4f %10.4f",
                std::string(controllers::GridName(r.kind)).c_str(),
                static_cast<unsigned long long>(r.vertices), r.ratio_to_truncated_octahedron,
                r.volumetric_quotient, r.required_comm_ratio);
    if (offsets > 0)
      std::printf("   %8.1f ± %-6.1f %6.3f", r.vertices_mean, r.vertices_sd, r.ratio_mean);
    std::printf("\n");
  }
  return 0;
}

}  // namespace swarm3d::scenarios
