// The extension module ridersim._ridersim. The package's pure-Python layer (ridersim/__init__.py) is
// what users call; this module gives it plain values and NumPy arrays.
//
// Errors: InputError (bad input, the command line's exit status 2) becomes ridersim.InputError, a
// ValueError whose message is the command line's (file:line:col: error: key: message, one line per
// problem) and whose `diagnostics` list each problem's file, line, column, key and message; IoError
// becomes ridersim.IoError, an OSError with the file in `filename`. Anything else keeps pybind11's
// mapping (std::runtime_error: RuntimeError).

#include "python/bindings.h"

#include "core/diagnostics.h"

namespace py = pybind11;

namespace ridersim::python {

namespace {

py::list diagnosticsOf(const InputError& e) {
  py::list out;
  for (const Diagnostic& d : e.diagnostics())
    out.append(py::dict(py::arg("severity") = d.severity == Diagnostic::Severity::Error ? "error" : "warning",
                        py::arg("file") = d.file, py::arg("line") = d.line, py::arg("column") = d.column,
                        py::arg("key") = d.key, py::arg("message") = d.message));
  return out;
}

/// Raises an instance of `type` made from `args`, with extra attributes.
void raise(const py::object& type, const py::tuple& args, const py::dict& attributes) {
  py::object error = type(*args);
  for (const auto& [name, value] : attributes) py::setattr(error, name, value);
  PyErr_SetObject(type.ptr(), error.ptr());
}

}  // namespace

}  // namespace ridersim::python

PYBIND11_MODULE(_ridersim, m) {
  using namespace ridersim::python;
  m.doc() = "ridersim's library, for the package `ridersim` (use that: help(ridersim))";
  // Kept alive by the module, which holds a reference in its attributes.
  static py::exception<ridersim::InputError> inputError(m, "InputError", PyExc_ValueError);
  static py::exception<ridersim::IoError> ioError(m, "IoError", PyExc_OSError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ridersim::InputError& e) {
      raise(inputError, py::make_tuple(e.what()), py::dict(py::arg("diagnostics") = diagnosticsOf(e)));
    } catch (const ridersim::IoError& e) {
      raise(ioError, py::make_tuple(e.what()), py::dict(py::arg("filename") = e.path(), py::arg("reason") = e.reason()));
    }
  });
  bindRun(m);
  bindStudy(m);
  bindTools(m);
}
