// The extension module chairnav._core: version, then one bind_<area> call per area.
#include "bindings.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_core, m) {
  m.doc() = "chairnav's C++ core: D* Lite, PSO motion planning and the closed-loop simulator.";
  m.attr("__version__") = CHAIRNAV_VERSION;
  // chairnav::InvalidArgument derives std::invalid_argument, which pybind11 already raises as
  // ValueError with the C++ message.
  m.def(
      "_from_fields", [](const py::object& cls, const py::dict& fields) { return cls(**fields); },
      "Class(**fields): how params objects are unpickled.");
  chairnav_py::bind_core(m);
  chairnav_py::bind_planning(m);
  chairnav_py::bind_local(m);
  chairnav_py::bind_smoothing(m);
  chairnav_py::bind_navigation(m);
  chairnav_py::bind_footprint_search(m);
  chairnav_py::guard_classes(m);
}
