#pragma once
// Shared pieces of the pybind11 bindings: the bind_<area> entry points and type casters.
// The bindings only translate: numpy and tuples in, the C++ API, numpy and tuples out.

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "chairnav/geometry.hpp"
#include "chairnav/grid.hpp"

namespace chairnav_py {

void bind_core(pybind11::module_& m);        // geometry, footprint, world, grid, kinematics
void bind_planning(pybind11::module_& m);    // D* Lite, A*, way-points
void bind_local(pybind11::module_& m);       // PSO and the local planners
void bind_navigation(pybind11::module_& m);  // sensor, navigator, metrics

/// A (rows, cols) occupancy array (bool or any integer dtype; nonzero = blocked; float only if
/// finite) as row-major bytes, copied once. Throws ValueError naming `what` for a bad array.
std::vector<std::uint8_t> occupancy_bytes(const pybind11::handle& array, int& rows, int& cols,
                                          const char* what = "blocked");

/// (N, 2) integer array or sequence of (row, col) pairs -> cells. Throws ValueError.
std::vector<chairnav::Cell> cells_from(const pybind11::handle& obj, const char* what = "cells");

/// Any 2-element sequence or array -> a point [m]; ValueError "<what> must be a pair of numbers".
chairnav::Vec2 vec2_from(const pybind11::handle& obj, const char* what);

/// ((xmin, xmax), (ymin, ymax)) -> a box [m]; ValueError showing the expected shape.
chairnav::Aabb2 bounds_from(const pybind11::handle& obj);

}  // namespace chairnav_py

namespace pybind11::detail {

/// chairnav::Cell <-> a 2-tuple (row, col) of Python ints.
template <>
struct type_caster<chairnav::Cell> {
  PYBIND11_TYPE_CASTER(chairnav::Cell, const_name("tuple[int, int]"));

  bool load(handle src, bool) {
    if (!src || PyUnicode_Check(src.ptr()) || !PySequence_Check(src.ptr())) return false;
    auto seq = reinterpret_borrow<sequence>(src);
    if (seq.size() != 2) return false;
    for (int k = 0; k < 2; ++k) {
      object item = seq[k];
      // Accept Python and numpy integers, reject floats and bools' look-alikes silently failing.
      if (PyFloat_Check(item.ptr())) return false;
      object idx = reinterpret_steal<object>(PyNumber_Index(item.ptr()));
      if (!idx) {
        PyErr_Clear();
        return false;
      }
      const long v = PyLong_AsLong(idx.ptr());
      if (v == -1 && PyErr_Occurred()) {
        PyErr_Clear();
        return false;
      }
      (k == 0 ? value.row : value.col) = static_cast<int>(v);
    }
    return true;
  }

  static handle cast(const chairnav::Cell& c, return_value_policy, handle) {
    return make_tuple(c.row, c.col).release();
  }
};

}  // namespace pybind11::detail
