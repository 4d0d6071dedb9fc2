// The extension module horde._horde; python/horde/__init__.py is the package users import.
#include "python/src/bindings.h"

PYBIND11_MODULE(_horde, m) {
  m.doc() = "Horde's C++ runtime: compiled models and running Hordes (import horde, not this module)";
  horde::python::bind_model(m);
  horde::python::bind_horde(m);
}
