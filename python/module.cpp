// swarm3d._core: the C++ side of `import swarm3d`.
#include "python/module.h"

PYBIND11_MODULE(_core, m) {
  m.doc() = "swarm3d's engine, scenarios and grids (use the swarm3d package, not this module)";
  m.attr("__version__") = SWARM3D_VERSION;
  swarm3d::python::BindRun(m);
  swarm3d::python::BindWorld(m);
  swarm3d::python::BindLattice(m);
}
