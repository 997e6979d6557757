// subgrade.soft_contact: the paper's validation case, DEM and reference as numpy arrays keyed by
// the columns of soft_contact.csv.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>

#include "bindings.hpp"
#include "core/error.hpp"
#include "io/result_schema.hpp"
#include "scenarios/soft_contact.hpp"

namespace py = pybind11;

namespace subgrade::python {

namespace {

/// soft-contact's run for (dt, t_end) as a dict of arrays, column names from io::SoftContactCsv
/// in its order (t; x, y, R of the DEM; x, y, R of the reference).
py::dict softContact(double dt, double t_end) {
  scenarios::SoftContactConfig cfg;
  cfg.dt = dt;
  cfg.t_end = t_end;
  const auto problems = scenarios::validate(cfg);
  if (!problems.empty()) throw InputError(problems);
  scenarios::SoftContactDem dem;
  reference::SoftContactSolution ref;
  {
    py::gil_scoped_release release;
    withTranslatedErrors([&] {
      dem = scenarios::runSoftContactDem(cfg);
      ref = scenarios::runSoftContactReference(cfg);
    });
  }
  const size_t n = std::min(dem.rows.size(), ref.samples.size());
  const auto& cols = io::SoftContactCsv::columns;
  std::array<py::array_t<double>, 7> a;
  for (auto& x : a) x = py::array_t<double>(static_cast<py::ssize_t>(n));
  std::array<double*, 7> p;
  for (size_t k = 0; k < 7; ++k) p[k] = a[k].mutable_data();
  for (size_t i = 0; i < n; ++i) {
    const auto& d = dem.rows[i];
    const auto& r = ref.samples[i];
    const double v[7] = {d.t, d.x, d.y, d.R, r.x, r.y, r.R};
    for (size_t k = 0; k < 7; ++k) p[k][i] = v[k];
  }
  py::dict out;
  for (size_t k = 0; k < 7; ++k) out[py::str(std::string(cols[k]))] = a[k];
  out["episodes"] = dem.episodes;
  out["steps"] = dem.steps;
  out["m_I"] = dem.m_I;
  return out;
}

}  // namespace

void bindSoftContact(py::module_& m) {
  m.def("soft_contact", &softContact, py::arg("dt") = scenarios::SoftContactConfig{}.dt,
        py::arg("t_end") = scenarios::SoftContactConfig{}.t_end,
        "The soft-contact validation (paper 2.2.2): DEM at step dt [s] to t_end [s] and the "
        "reference DAE, sampled every 1 ms. Returns a dict of numpy arrays keyed by the columns "
        "of soft_contact.csv (t [s]; x, y [m] positive down and R [N], DEM then reference), plus "
        "episodes, steps and m_I [kg].");
}

}  // namespace subgrade::python
