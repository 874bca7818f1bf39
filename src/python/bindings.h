#pragma once
// The parts of the extension module ridersim._ridersim, each adding its functions to the module
// (bindings.cpp creates it and maps the library's errors to Python exceptions).

#include <pybind11/pybind11.h>

namespace ridersim::python {

void bindRun(pybind11::module_& m);    ///< run (run_binding.cpp)
void bindStudy(pybind11::module_& m);  ///< sweep (study_binding.cpp)
void bindTools(pybind11::module_& m);  ///< scale, design, population (tools_binding.cpp)

}  // namespace ridersim::python
