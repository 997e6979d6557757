#pragma once
/// The pieces of the Python module _subgrade, one function per source file, and the C++ errors
/// the module turns into Python exceptions.
#include <pybind11/pybind11.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "core/error.hpp"

namespace subgrade::python {

/// A run that failed after its input was accepted (an unhealthy step, another error): raised in
/// Python as subgrade.SimulationError with the CLI's message.
class SimulationFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Calls `work` and passes on what it throws as the module's three error kinds: InputError and
/// IoError as they are, any other std::exception as SimulationFailure.
template <class Work>
decltype(auto) withTranslatedErrors(Work&& work) {
  try {
    return work();
  } catch (const InputError&) {
    throw;
  } catch (const IoError&) {
    throw;
  } catch (const std::exception& e) {
    throw SimulationFailure(e.what());
  }
}

/// Registers subgrade.Burgers.
void bindBurgers(pybind11::module_& m);
/// Registers subgrade.soft_contact.
void bindSoftContact(pybind11::module_& m);
/// Registers the C++ side of subgrade.PlateLoad.
void bindPlateLoad(pybind11::module_& m);

}  // namespace subgrade::python
