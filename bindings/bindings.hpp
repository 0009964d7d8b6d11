#pragma once
// Shared pieces of the pybind11 bindings: the bind_<area> entry points and type casters.
// The bindings only translate: numpy and tuples in, the C++ API, numpy and tuples out.

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstring>
#include <limits>
#include <memory>
#include <string>

#include "chairnav/geometry.hpp"
#include "chairnav/grid.hpp"
#include "chairnav/world.hpp"

namespace chairnav_py {

void bind_core(pybind11::module_& m);              // geometry, footprint, world, grid, kinematics
void bind_planning(pybind11::module_& m);          // D* Lite, A*, way-points
void bind_local(pybind11::module_& m);             // PSO and the local planners
void bind_navigation(pybind11::module_& m);        // sensor, navigator, metrics
void bind_smoothing(pybind11::module_& m);         // the velocity smoother
void bind_footprint_search(pybind11::module_& m);  // footprint-aware Hybrid-A*

/// The metaclass every chairnav class is created with (guard.cpp): with guard_classes() after
/// binding, no object can be made by __new__ alone (its C++ value would be uninitialised).
pybind11::metaclass guarded();
/// Installs the __new__ guard on every class of `m` created with guarded().
void guard_classes(pybind11::module_& m);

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

/// A World argument, shared with whoever keeps it (a planner reads it after the call returns):
/// ValueError naming what was passed instead.
std::shared_ptr<const chairnav::World> world_from(const pybind11::handle& obj,
                                                  const char* what = "world");

/// (N, 3) array of poses (x, y, theta) [m, rad].
pybind11::array_t<double> poses_array(const std::vector<chairnav::Pose2>& poses);

/// repr() for a message, cut to 60 characters: an array's or a long list's repr can run to pages.
std::string short_repr(const pybind11::handle& obj);

/// The errors of a bad cell, shared by the cell caster and the cell-array path of cells_from.
inline constexpr char kNotACell[] = "a cell must be a (row, col) pair of integers";
inline constexpr char kCellOutOfRange[] = "a cell index must fit in 32 bits (|index| < 2^31)";

}  // namespace chairnav_py

namespace pybind11::detail {

/// chairnav::Cell <-> a 2-tuple (row, col) of Python ints. Anything else passed as a cell raises
/// ValueError naming it rather than failing the overload: no binding overloads a cell argument, so
/// pybind11's "incompatible function arguments" would only hide what was wrong.
template <>
struct type_caster<chairnav::Cell> {
  PYBIND11_TYPE_CASTER(chairnav::Cell, const_name("tuple[int, int]"));

  bool load(handle src, bool) {
    if (!src) return false;
    const bool pair = !PyUnicode_Check(src.ptr()) && !PyBytes_Check(src.ptr()) &&
                      PySequence_Check(src.ptr()) && PySequence_Size(src.ptr()) == 2;
    if (!pair) {
      PyErr_Clear();  // PySequence_Size on a non-sized object
      fail(src, chairnav_py::kNotACell);
    }
    auto seq = reinterpret_borrow<sequence>(src);
    for (int k = 0; k < 2; ++k) {
      object item = seq[k];
      // Python and numpy integers; floats and bools are mistakes, not indices.
      if (PyFloat_Check(item.ptr()) || PyBool_Check(item.ptr()) ||
          std::strncmp(Py_TYPE(item.ptr())->tp_name, "numpy.bool", 10) == 0) {
        fail(src, chairnav_py::kNotACell);
      }
      object idx = reinterpret_steal<object>(PyNumber_Index(item.ptr()));
      if (!idx) {
        PyErr_Clear();
        fail(src, chairnav_py::kNotACell);
      }
      int overflow = 0;
      const long long v = PyLong_AsLongLongAndOverflow(idx.ptr(), &overflow);
      if (overflow != 0 || v < std::numeric_limits<int>::min() ||
          v > std::numeric_limits<int>::max()) {
        fail(src, chairnav_py::kCellOutOfRange);
      }
      (k == 0 ? value.row : value.col) = static_cast<int>(v);
    }
    return true;
  }

  [[noreturn]] static void fail(handle src, const char* what) {
    throw value_error(std::string(what) + ", got " + chairnav_py::short_repr(src));
  }

  static handle cast(const chairnav::Cell& c, return_value_policy, handle) {
    return make_tuple(c.row, c.col).release();
  }
};

}  // namespace pybind11::detail
