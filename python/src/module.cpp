// shipman._shipman: the extension module (docs/python.md). Bad input becomes
// shipman.InputError (python/shipman/errors.py) carrying the library's problems, each
// with file, line, key and message; an output that cannot be written, shipman.OutputError.
// tune_heap is the programs' heap setting (apps/common/heap_tuning.hpp), not the engine's:
// bound here so that a Python process can opt in, once, for the whole process.

#include <exception>

#include "binding.hpp"
#include "heap_tuning.hpp"
#include "shipman/core/errors.hpp"
#include "shipman/core/provenance.hpp"

namespace shipman::python {
namespace {

void translate_errors(std::exception_ptr error) {
  try {
    if (error) std::rethrow_exception(error);
  } catch (const InputError& e) {
    const py::object cls = py::module_::import("shipman.errors").attr("InputError");
    py::list problems;
    for (const InputProblem& q : e.problems()) problems.append(py::make_tuple(q.file, q.line, q.key, q.message));
    const py::object exception = cls(e.what(), problems);
    PyErr_SetObject(cls.ptr(), exception.ptr());
  } catch (const OutputError& e) {
    const py::object cls = py::module_::import("shipman.errors").attr("OutputError");
    PyErr_SetString(cls.ptr(), e.what());
  }
}

}  // namespace
}  // namespace shipman::python

PYBIND11_MODULE(_shipman, m) {
  namespace py = pybind11;
  m.doc() = "shipman's engine library, bound with pybind11; use the package shipman (docs/python.md)";
  m.attr("library_version") = std::string(shipman::shipman_version());
  py::register_exception_translator(&shipman::python::translate_errors);
  shipman::python::bind_ship(m);
  shipman::python::bind_prediction(m);
  shipman::python::bind_study(m);
  m.def("tune_heap", &shipman::back_heap_with_huge_pages,
        "glibc's heap as the CLI sets it (apps/common/heap_tuning.hpp): for the whole process, opt-in; call once, "
        "first");
}
