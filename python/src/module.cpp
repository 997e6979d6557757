// The Python module _subgrade (re-exported by the package subgrade): exceptions and the parts.
#include <Python.h>

#include "bindings.hpp"
#include "core/error.hpp"
#include "core/version.hpp"

namespace py = pybind11;

namespace {

/// A new exception class subgrade.NAME with the given bases, added to the module.
py::object makeException(py::module_& m, const char* name, py::tuple bases, const char* doc) {
  const std::string qualified = std::string("subgrade.") + name;
  PyObject* t = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases.ptr(), nullptr);
  if (t == nullptr) throw py::error_already_set();
  py::object type = py::reinterpret_steal<py::object>(t);
  m.attr(name) = type;
  return type;
}

/// Raises `type` with `message` and the attribute problems (a list of one-line strings).
void raise(py::handle type, const std::string& message, const py::list& problems) {
  py::object exc = type(message);
  exc.attr("problems") = problems;
  PyErr_SetObject(type.ptr(), exc.ptr());
}

}  // namespace

PYBIND11_MODULE(_subgrade, m) {
  m.doc() = "subgrade: DEM granular layers on a viscoelastic (Burgers) foundation";
  m.attr("__version__") = subgrade::version();
  py::object base = makeException(m, "SubgradeError", py::make_tuple(py::handle(PyExc_Exception)),
                                  "Base class of the errors of subgrade.");
  // Handles that are never released: the translator may run until the interpreter ends.
  static py::handle input_error =
      makeException(m, "InputError", py::make_tuple(base, py::handle(PyExc_ValueError)),
                    "Bad input: .problems lists every problem, one line each (exit status 2 in "
                    "the CLI).")
          .release();
  static py::handle io_error =
      makeException(m, "IoError", py::make_tuple(base, py::handle(PyExc_OSError)),
                    "A file could not be read or written (exit status 2 in the CLI).")
          .release();
  static py::handle simulation_error =
      makeException(m, "SimulationError", py::make_tuple(base, py::handle(PyExc_RuntimeError)),
                    "The run failed after its input was accepted, e.g. an unhealthy step (exit "
                    "status 3 in the CLI).")
          .release();
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const subgrade::InputError& e) {
      py::list problems;
      std::string message;
      for (const auto& s : e.problems()) {
        problems.append(s);
        message += (message.empty() ? "" : "\n") + s;
      }
      raise(input_error, message, problems);
    } catch (const subgrade::IoError& e) {
      py::list problems;
      problems.append(e.what());
      raise(io_error, e.what(), problems);
    } catch (const subgrade::python::SimulationFailure& e) {
      py::list problems;
      problems.append(e.what());
      raise(simulation_error, e.what(), problems);
    }
  });
  subgrade::python::bindBurgers(m);
  subgrade::python::bindSoftContact(m);
  subgrade::python::bindPlateLoad(m);
}
