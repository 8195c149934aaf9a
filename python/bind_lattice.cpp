// The geometry C++ controllers share, for controllers written in Python: the four grids of
// thesis ch. 2 (vertices as integer index triples, positions as arrays, the same exact
// nearest-vertex rule and neighbourhoods; controllers/lattice.h) and the stations vehicles sent
// to one point hold about it (controllers/stations.h).
#include <pybind11/stl.h>

#include <string>
#include <tuple>
#include <vector>

#include "controllers/lattice.h"
#include "controllers/stations.h"
#include "python/convert.h"
#include "python/module.h"

namespace swarm3d::python {
namespace {

using controllers::Lattice;
using controllers::VertexIndex;
using Index = std::tuple<int32_t, int32_t, int32_t>;

Index ToTuple(const VertexIndex& v) { return {v.i, v.j, v.k}; }
VertexIndex FromTuple(const Index& t) { return {std::get<0>(t), std::get<1>(t), std::get<2>(t)}; }

controllers::Neighbourhood NeighbourhoodOf(const std::string& name) {
  controllers::Neighbourhood n;
  if (!controllers::ParseNeighbourhood(name, n)) {
    throw py::value_error("neighbourhood: " + name + " is not face, nearest or index27");
  }
  return n;
}

}  // namespace

void BindLattice(py::module_& m) {
  py::class_<Lattice>(m, "Lattice",
                      "A space-filling grid of thesis ch. 2 whose cells have circumradius R_s.")
      .def(py::init([](const std::string& kind, double sensing_range_m, const py::object& origin,
                       double yaw_rad, double pitch_rad) {
             controllers::GridKind k;
             if (!controllers::ParseGridKind(kind, k)) {
               throw py::value_error("kind: " + kind +
                                     " is not truncated_octahedron, cube, hexagonal_prism or "
                                     "rhombic_dodecahedron");
             }
             if (!(sensing_range_m > 0.0)) throw py::value_error("sensing_range_m: must be > 0");
             controllers::GridFrame frame;
             frame.origin_m = ToVec3(origin, "origin");
             frame.yaw_rad = yaw_rad;
             frame.pitch_rad = pitch_rad;
             return Lattice(k, sensing_range_m, frame);
           }),
           py::arg("kind"), py::arg("sensing_range_m"),
           py::arg("origin") = py::make_tuple(0.0, 0.0, 0.0), py::arg("yaw_rad") = 0.0,
           py::arg("pitch_rad") = 0.0)
      .def_property_readonly("kind",
                             [](const Lattice& l) { return std::string(GridName(l.kind())); })
      .def_property_readonly("sensing_range_m", &Lattice::sensing_range_m)
      .def(
          "nearest",
          [](const Lattice& l, const py::object& p) {
            return ToTuple(l.Nearest(ToVec3(p, "point")));
          },
          "the vertex nearest a point, as (i, j, k)")
      .def("position",
           [](const Lattice& l, const Index& v) { return ToArray(l.Position(FromTuple(v))); })
      .def(
          "neighbours",
          [](const Lattice& l, const Index& v, const std::string& n) {
            std::vector<Index> out;
            for (const VertexIndex& u : l.Neighbours(FromTuple(v), NeighbourhoodOf(n))) {
              out.push_back(ToTuple(u));
            }
            return out;
          },
          py::arg("vertex"), py::arg("neighbourhood") = "face")
      .def(
          "vertices_in",
          [](const Lattice& l, const py::object& lo, const py::object& hi, bool covering) {
            std::vector<Index> out;
            const engine::Box box{ToVec3(lo, "min"), ToVec3(hi, "max")};
            for (const VertexIndex& v :
                 l.VerticesIn(box, covering ? controllers::VertexSet::kCovering
                                            : controllers::VertexSet::kInside)) {
              out.push_back(ToTuple(v));
            }
            return out;
          },
          py::arg("min"), py::arg("max"), py::arg("covering") = false,
          "the region's vertices (inside it, or every vertex whose cell meets it), sorted")
      .def_property_readonly("vertex_spacing_m", &Lattice::VertexSpacing)
      .def_property_readonly("volumetric_quotient", &Lattice::VolumetricQuotient)
      .def_property_readonly("required_comm_ratio", &Lattice::RequiredCommRatio);

  m.def(
      "assign_station",
      [](uint32_t self_id, int32_t held, const std::vector<std::pair<uint32_t, int32_t>>& others) {
        std::vector<controllers::StationClaim> claims;
        for (const auto& [id, index] : others) claims.push_back({id, index});
        return controllers::AssignStation(self_id, held, claims);
      },
      py::arg("self_id"), py::arg("held"), py::arg("others"),
      "this vehicle's station among the holders of one point: others are the (id, station) "
      "its neighbours last said they hold there (-1: none yet)");
  m.def(
      "station_point",
      [](const py::object& base, int32_t index, double spacing_m, bool can_hover,
         const py::object& lo, const py::object& hi) {
        if (!(spacing_m > 0.0)) throw py::value_error("spacing_m: must be > 0");
        return ToArray(controllers::StationPoint(ToVec3(base, "base"), index, spacing_m, can_hover,
                                                 {ToVec3(lo, "min"), ToVec3(hi, "max")}));
      },
      py::arg("base"), py::arg("index"), py::arg("spacing_m"), py::arg("can_hover"), py::arg("min"),
      py::arg("max"),
      "where station `index` about the shared point base lies, inside the box [min, max]");
}

}  // namespace swarm3d::python
