// subgrade.Burgers: the C++ Burgers element (rheology::BurgersStepper) with its state, plus the
// closed-form creep compliance and complex stiffness of the same parameters.
#include <pybind11/complex.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cmath>
#include <complex>
#include <optional>

#include "bindings.hpp"
#include "core/error.hpp"
#include "rheology/burgers.hpp"

namespace py = pybind11;
using subgrade::rheology::BurgersParams;
using subgrade::rheology::BurgersState;
using subgrade::rheology::BurgersStepper;

namespace subgrade::python {

namespace {

/// One scalar Burgers element and its state. The propagator is built for a time step and
/// rebuilt when step() is called with another one (the state carries over unchanged).
class PyBurgers {
 public:
  PyBurgers(double k1, double c1, double k2, double c2) : m_p{k1, c1, k2, c2} {
    const auto problems = rheology::validate(m_p);
    if (!problems.empty()) throw InputError(problems);
  }

  /// Advances over one step of dt [s] to displacement u [m]; returns the element force [N].
  double step(double u, double dt) {
    m_force = stepper(dt).step(m_state, u);
    return m_force;
  }

  /// step() for each displacement of u in turn, looping in C++ [N].
  py::array_t<double> stepMany(
      const py::array_t<double, py::array::c_style | py::array::forcecast>& u, double dt) {
    const BurgersStepper& s = stepper(dt);
    const auto in = u.unchecked<1>();
    py::array_t<double> out(in.shape(0));
    auto o = out.mutable_unchecked<1>();
    for (py::ssize_t i = 0; i < in.shape(0); ++i) o(i) = s.step(m_state, in(i));
    if (in.shape(0) > 0) m_force = o(in.shape(0) - 1);
    return out;
  }

  /// The force one step of dt would give at u, without advancing [N].
  double peek(double u, double dt) { return stepper(dt).peek(m_state, u); }
  /// dF/du of one step of dt [N/m].
  double effectiveStiffness(double dt) { return stepper(dt).effectiveStiffness(); }

  /// Creep compliance J(t) = u(t)/F0 of the relaxed element under a constant force from t = 0:
  /// the series sum 1/k1 + t/c1 + (1 - exp(-k2 t/c2))/k2 of the parts switched on [m/N].
  double creepCompliance(double t) const {
    double j = std::isinf(m_p.k1) ? 0.0 : 1.0 / m_p.k1;
    if (m_p.maxwellDashpotOn()) j += t / m_p.c1;
    if (m_p.kelvinVoigtOn()) j += -std::expm1(-m_p.k2 * t / m_p.c2) / m_p.k2;
    return j;
  }

  /// Complex stiffness K*(omega) = F/u under u = exp(i omega t), the inverse of the series
  /// compliance 1/k1 + 1/(i omega c1) + 1/(k2 + i omega c2) [N/m].
  std::complex<double> complexStiffness(double omega) const {
    using C = std::complex<double>;
    C j = std::isinf(m_p.k1) ? C(0.0) : C(1.0 / m_p.k1);
    if (m_p.maxwellDashpotOn()) j += 1.0 / C(0.0, omega * m_p.c1);
    if (m_p.kelvinVoigtOn()) j += 1.0 / C(m_p.k2, omega * m_p.c2);
    return 1.0 / j;
  }

  const BurgersParams& params() const { return m_p; }
  BurgersState& state() { return m_state; }
  double force() const { return m_force; }
  void reset() {
    m_state = {};
    m_force = 0.0;
  }
  const char* model() const { return rheology::modelName(rheology::classify(m_p)); }

 private:
  const BurgersStepper& stepper(double dt) {
    if (!m_stepper || m_stepper->dt() != dt) m_stepper.emplace(m_p, dt);
    return *m_stepper;
  }

  BurgersParams m_p;
  BurgersState m_state;
  double m_force = 0.0;
  std::optional<BurgersStepper> m_stepper;
};

}  // namespace

void bindBurgers(py::module_& m) {
  py::class_<BurgersState>(m, "BurgersState",
                           "Internal state of a Burgers element: s, z, u_prev [m].")
      .def(py::init<>())
      .def(py::init([](double s, double z, double u_prev) {
             return BurgersState{s, z, u_prev};
           }),
           py::arg("s"), py::arg("z"), py::arg("u_prev"))
      .def_readwrite("s", &BurgersState::s, "displacement of the Maxwell dashpot c1 [m]")
      .def_readwrite("z", &BurgersState::z, "displacement of the Kelvin-Voigt branch [m]")
      .def_readwrite("u_prev", &BurgersState::u_prev, "total displacement at the last step [m]")
      .def("__repr__", [](const BurgersState& s) {
        return "BurgersState(s=" + formatValue(s.s) + ", z=" + formatValue(s.z) +
               ", u_prev=" + formatValue(s.u_prev) + ")";
      });

  py::class_<PyBurgers>(m, "Burgers",
                        "The Burgers element: Maxwell spring k1 [N/m] and dashpot c1 [N s/m] in "
                        "series with a Kelvin-Voigt branch k2 [N/m] || c2 [N s/m]. A negative c1 "
                        "switches the Maxwell dashpot off, a negative c2 the Kelvin-Voigt branch; "
                        "k1 = inf is a rigid Maxwell spring. Invalid parameters raise InputError.")
      .def(py::init<double, double, double, double>(), py::arg("k1"), py::arg("c1"), py::arg("k2"),
           py::arg("c2"))
      .def("step", &PyBurgers::step, py::arg("u"), py::arg("dt"),
           "Advances over one step dt [s] to displacement u [m]; returns the force [N] (positive "
           "when extended). A new dt rebuilds the exact propagator; the state carries over.")
      .def("step_many", &PyBurgers::stepMany, py::arg("u"), py::arg("dt"),
           "step() for each displacement of the array u [m] in turn; returns the forces [N].")
      .def("peek", &PyBurgers::peek, py::arg("u"), py::arg("dt"),
           "The force [N] one step of dt [s] to u [m] would give, without advancing.")
      .def("effective_stiffness", &PyBurgers::effectiveStiffness, py::arg("dt"),
           "dF/du over one step of dt [s] [N/m].")
      .def("creep_compliance", &PyBurgers::creepCompliance, py::arg("t"),
           "Closed-form creep compliance J(t) = u(t)/F0 under a constant force from t = 0 [m/N].")
      .def(
          "creep_compliance",
          [](const PyBurgers& b, const py::array_t<double, py::array::forcecast>& t) {
            return py::vectorize([&b](double x) { return b.creepCompliance(x); })(t);
          },
          py::arg("t"))
      .def("complex_stiffness", &PyBurgers::complexStiffness, py::arg("omega"),
           "Closed-form complex stiffness K*(omega) = F/u at angular frequency omega [rad/s] "
           "[N/m].")
      .def("reset", &PyBurgers::reset, "Back to the relaxed state at u = 0.")
      .def_property_readonly("force", &PyBurgers::force, "force after the last step [N]")
      .def_property(
          "state", [](PyBurgers& b) { return b.state(); },
          [](PyBurgers& b, const BurgersState& s) { b.state() = s; },
          "a copy of the state (s, z, u_prev) [m]; assign a BurgersState to set it")
      .def_property_readonly("model", &PyBurgers::model,
                             "elastic, maxwell, kelvin-voigt, zener or burgers")
      .def_property_readonly(
          "k1", [](const PyBurgers& b) { return b.params().k1; }, "[N/m]")
      .def_property_readonly(
          "c1", [](const PyBurgers& b) { return b.params().c1; }, "[N s/m]")
      .def_property_readonly(
          "k2", [](const PyBurgers& b) { return b.params().k2; }, "[N/m]")
      .def_property_readonly(
          "c2", [](const PyBurgers& b) { return b.params().c2; }, "[N s/m]")
      .def("__repr__", [](const PyBurgers& b) {
        const auto& p = b.params();
        return "Burgers(k1=" + formatValue(p.k1) + ", c1=" + formatValue(p.c1) +
               ", k2=" + formatValue(p.k2) + ", c2=" + formatValue(p.c2) + ")";
      });
}

}  // namespace subgrade::python
