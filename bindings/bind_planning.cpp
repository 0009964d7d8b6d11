// Placeholder: filled by its issue.
#include "bindings.hpp"

namespace chairnav_py {
void bind_planning(pybind11::module_& /*m*/) {}
}  // namespace chairnav_py
