// The swarm3d Python module's parts (python/swarm3d/__init__.py is its Python face): the scenario
// side (load, run, batch), the world side (World, snapshots, Python agents) and the grids.
#pragma once

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "scenarios/loader.h"
#include "scenarios/runner.h"
#include "scenarios/scenario.h"

namespace swarm3d::python {

namespace py = pybind11;

/// A loaded scenario and how it was loaded (a batch reloads it with its variants).
struct PyScenario {
  std::string path;
  std::vector<std::string> sets;
  scenarios::Warnings warnings;
  scenarios::Scenario scenario;
};

/// The Python Result of a run.
py::object ResultObject(const scenarios::RunResult& result);

void BindRun(py::module_& m);
void BindWorld(py::module_& m);
void BindLattice(py::module_& m);

}  // namespace swarm3d::python
