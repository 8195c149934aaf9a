// The `swarm3d` program: a table of subcommands, each a Cmd* of scenarios/commands.h that gets
// the arguments after its name.
#include <exception>
#include <iostream>
#include <string_view>

#include "scenarios/commands.h"
#include "scenarios/ranks.h"
#include "scenarios/trial_farm.h"

namespace {

struct Subcommand {
  std::string_view name;
  int (*run)(int argc, char** argv);
  std::string_view summary;
};

constexpr Subcommand kSubcommands[] = {
    {"run", swarm3d::scenarios::CmdRun, "run a scenario file; write metrics.csv, summary.json"},
    {"algorithms", swarm3d::scenarios::CmdAlgorithms,
     "list the algorithms with their parameters and defaults"},
    {"batch", swarm3d::scenarios::CmdBatch, "run many seeded trials; trials.csv and statistics"},
    {"check", swarm3d::scenarios::CmdCheck,
     "run the scenarios with an expect: block as tests; exit 1 on a failed expectation"},
    {"tune", swarm3d::scenarios::CmdTune, "tune scenario parameters for a summary metric"},
    {"reproduce", swarm3d::scenarios::CmdReproduce,
     "run the thesis's experiments; REPORT.md beside the thesis's tables"},
    {"grids", swarm3d::scenarios::CmdGrids,
     "compare the four space-filling grids over a region (vertices, quotient, R_c/R_s)"},
};

void PrintUsage(std::ostream& out) {
  out << "usage: swarm3d COMMAND [ARGS]   (swarm3d COMMAND --help for its options)\n"
         "Simulates decentralized 3D mobile robotic sensor networks on Bullet.\n"
         "commands:\n";
  for (const auto& c : kSubcommands) {
    out << "  " << c.name << std::string(12 - c.name.size(), ' ') << c.summary << '\n';
  }
}

int Main(int argc, char** argv) {
  if (argc < 2) {
    PrintUsage(std::cerr);
    return 2;
  }
  const std::string_view name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    PrintUsage(std::cout);
    return 0;
  }
  if (name == "--version") {
    std::cout << "swarm3d " << SWARM3D_VERSION << '\n';
    return 0;
  }
  for (const auto& c : kSubcommands) {
    if (c.name != name) continue;
    try {
      return c.run(argc - 2, argv + 2);
    } catch (const std::exception& e) {
      std::cerr << "swarm3d " << name << ": " << e.what() << '\n';
      return 1;
    }
  }
  std::cerr << "swarm3d: unknown command '" << name << "' (see swarm3d --help)\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  // under mpirun, rank 0 runs the command and the other ranks serve it trials
  const swarm3d::scenarios::MpiSession mpi(argc, argv);
  if (swarm3d::scenarios::Rank() != 0) return swarm3d::scenarios::ServeTrials();
  const int status = Main(argc, argv);
  swarm3d::scenarios::ReleaseRanks(status);
  return status;
}
