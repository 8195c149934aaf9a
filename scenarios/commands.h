// The `swarm3d` subcommands. Each takes the arguments after its name and returns the exit status
// (0 ok, 1 runtime error, 2 bad usage or bad scenario). main.cpp dispatches on the name.
#pragma once

#include <exception>

namespace swarm3d::scenarios {

int CmdRun(int argc, char** argv);         ///< swarm3d run FILE [...]
int CmdGrids(int argc, char** argv);       ///< swarm3d grids --region LX,LY,LZ --rs R [...]
int CmdBatch(int argc, char** argv);       ///< swarm3d batch FILE --trials N [...]
int CmdTune(int argc, char** argv);        ///< swarm3d tune FILE --param k=lo:hi [...]
int CmdReproduce(int argc, char** argv);   ///< swarm3d reproduce [--trials N] [--out DIR]
int CmdCheck(int argc, char** argv);       ///< swarm3d check PATH... [--junit FILE]
int CmdAlgorithms(int argc, char** argv);  ///< swarm3d algorithms: names, params and docs

/// Prints a command's failure as one line and returns its exit status: 2 for a bad scenario
/// (LoadError, printed as is) or bad usage, 1 for anything else.
int ReportFailure(const std::exception& e);

}  // namespace swarm3d::scenarios
