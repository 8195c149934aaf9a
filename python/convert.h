// Conversions between swarm3d's C++ values and Python's: summaries as dicts, rows as NumPy
// columns, vectors as read-only arrays (a snapshot cannot be written through).
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstddef>
#include <string>
#include <vector>

#include "controllers/summary.h"
#include "engine/types.h"

namespace swarm3d::python {

namespace py = pybind11;

/// A fresh array of the given shape, filled by fill(data), then made read-only.
template <typename T, typename Fill>
py::array_t<T> ReadOnlyArray(const std::vector<py::ssize_t>& shape, Fill&& fill) {
  py::array_t<T> array(shape);
  fill(array.mutable_data());
  array.attr("flags").attr("writeable") = false;
  return array;
}

/// A Vec3 as a read-only array of 3.
inline py::array_t<double> ToArray(const engine::Vec3& v) {
  return ReadOnlyArray<double>({3}, [&](double* d) {
    d[0] = v.x;
    d[1] = v.y;
    d[2] = v.z;
  });
}

/// Any sequence of three numbers (tuple, list, array) as a Vec3; throws ValueError otherwise.
inline engine::Vec3 ToVec3(const py::handle& h, const char* what) {
  if (!py::isinstance<py::sequence>(h) && !py::isinstance<py::array>(h)) {
    throw py::value_error(std::string(what) + ": expected three numbers");
  }
  const py::sequence s = py::reinterpret_borrow<py::sequence>(h);
  if (py::len(s) != 3) throw py::value_error(std::string(what) + ": expected three numbers");
  return {s[0].cast<double>(), s[1].cast<double>(), s[2].cast<double>()};
}

/// Points as a read-only (n, 3) array.
template <typename Item, typename Get>
py::array_t<double> PointsArray(const std::vector<Item>& items, Get&& get) {
  const auto n = static_cast<py::ssize_t>(items.size());
  return ReadOnlyArray<double>({n, 3}, [&](double* d) {
    for (const Item& item : items) {
      const engine::Vec3 v = get(item);
      *d++ = v.x;
      *d++ = v.y;
      *d++ = v.z;
    }
  });
}

/// Scalars as a read-only (n,) array.
template <typename T, typename Item, typename Get>
py::array_t<T> ScalarArray(const std::vector<Item>& items, Get&& get) {
  return ReadOnlyArray<T>({static_cast<py::ssize_t>(items.size())}, [&](T* d) {
    for (const Item& item : items) *d++ = static_cast<T>(get(item));
  });
}

/// One summary value as Python: bool, int, float, str or a list of floats.
py::object ToPython(const controllers::SummaryValue& value);
/// A summary as a dict, keys in order.
py::dict SummaryDict(const controllers::Summary& summary);
/// metrics rows as {column: float array}, columns in order.
py::dict MetricsDict(const std::vector<std::string>& columns,
                     const std::vector<std::vector<double>>& rows);

}  // namespace swarm3d::python
