// Placeholder: filled by its issue.
#include "bindings.hpp"

namespace chairnav_py {
void bind_navigation(pybind11::module_& /*m*/) {}
}  // namespace chairnav_py
