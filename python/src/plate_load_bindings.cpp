// The C++ side of subgrade.PlateLoad: a configuration (preset or TOML file, overrides), its check
// and its run with the GIL released, progress callbacks and Ctrl-C as the CLI's SIGINT.
#include <pybind11/functional.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <exception>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "bindings.hpp"
#include "core/data_files.hpp"
#include "core/error.hpp"
#include "scenarios/plate_load/config.hpp"
#include "scenarios/plate_load/preflight.hpp"
#include "scenarios/plate_load/run.hpp"

namespace py = pybind11;
namespace fs = std::filesystem;
using subgrade::scenarios::PlateScenario;

namespace subgrade::python {

namespace {

/// An override's value as the CLI's --set text: bools as true/false, floats round-trip.
std::string overrideText(const py::handle& v) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
  // As a plain float: numpy scalars print their type in repr().
  if (py::isinstance<py::float_>(v))
    return py::repr(py::float_(v.cast<double>())).cast<std::string>();
  return py::str(v).cast<std::string>();
}

/// The scenarios of a --scenario value.
std::vector<PlateScenario> parseScenarios(const std::string& s) {
  if (s == "fixed") return {PlateScenario::Fixed};
  if (s == "viscoelastic") return {PlateScenario::Viscoelastic};
  if (s == "both") return {PlateScenario::Fixed, PlateScenario::Viscoelastic};
  if (s == "none") return {};
  throw InputError({"scenario " + s + " is unknown: allowed fixed, viscoelastic, both, none"});
}

/// A run's progress as the dict handed to the progress callable.
py::dict progressDict(const scenarios::RunProgress& p) {
  py::dict d;
  d["label"] = p.label;
  d["t"] = p.t;
  d["t_end"] = p.t_end;
  d["fraction"] = p.fraction;
  d["eta"] = p.eta_seconds;
  d["steps"] = p.steps;
  d["done"] = p.done;
  return d;
}

/// What runPlateLoad reports, as a dict.
py::dict infoDict(const scenarios::PlateLoadRunInfo& info, const fs::path& out) {
  py::dict d;
  d["out"] = out.string();
  d["particles"] = info.layer.particles;
  d["layer_thickness"] = info.layer.thickness;
  d["porosity"] = info.layer.porosity;
  d["coordination"] = info.layer.coordination;
  d["dt"] = info.dt;
  d["dt_rayleigh"] = info.dt_rayleigh;
  d["settle_wall_seconds"] = info.settle_wall_seconds;
  d["interrupted"] = info.interrupted;
  d["interrupted_at"] = info.interrupted_at;
  d["checkpoint"] = info.checkpoint.string();
  py::list sc;
  for (const auto& s : info.scenarios) {
    py::dict e;
    e["name"] = s.name;
    e["wall_seconds"] = s.wall_seconds;
    e["steps"] = s.steps;
    e["particle_steps_per_second"] = s.particle_steps_per_second;
    e["stopped_early"] = s.stopped_early;
    sc.append(e);
  }
  d["scenarios"] = sc;
  return d;
}

/// A plate load test configuration and its runs.
class PyPlateLoad {
 public:
  PyPlateLoad(const std::optional<std::string>& preset, const std::optional<std::string>& config,
              const std::optional<py::dict>& set) {
    if (preset && config)
      throw InputError({"preset = " + *preset + " and config = " + *config +
                        " are both given: allowed one of them"});
    fs::path file;
    if (config) {
      file = *config;
    } else {
      const std::string name = preset.value_or("quick");
      try {
        file = findDataFile("assets/presets/" + name + ".toml", "preset");
      } catch (const InputError& e) {
        throw InputError(
            {"preset " + name + " is unknown: allowed paper, quick, tiny (" + e.what() + ")"});
      }
    }
    m_cfg = scenarios::loadPlateLoadConfig(file);
    if (set) {
      std::vector<std::string> assignments;
      for (const auto& [k, v] : *set)
        assignments.push_back(py::str(k).cast<std::string>() + "=" + overrideText(v));
      scenarios::applyOverrides(m_cfg, assignments);
    }
    m_cfg.plate_mesh = findDataFile(m_cfg.plate_mesh, "plate.mesh").string();
  }

  /// The checks of plate-load --check: nothing written.
  py::dict check(const std::string& scenario, const std::string& out,
                 std::optional<int> threads) const {
    const scenarios::PlateLoadConfig cfg = withThreads(threads);
    scenarios::PlateLoadRunOptions opt;
    opt.out_dir = out;
    opt.scenarios = parseScenarios(scenario);
    const scenarios::CheckedInput in = scenarios::checkInput(cfg, opt);
    const scenarios::CheckedFolder f = scenarios::checkFolder(in.cfg, opt);
    const scenarios::RunEstimate e = scenarios::estimateRun(in, f, opt);
    py::dict d;
    d["particles"] = in.particles;
    d["dt"] = in.dt;
    d["dt_rayleigh"] = in.dt_rayleigh;
    d["steps"] = scenarios::loadingEndTime(in.cfg) / in.dt;
    d["estimated_wall_seconds"] = e.wall_seconds;
    d["estimated_bytes"] = e.total_bytes;
    d["reuses_specimen"] = !f.specimen_from.empty();
    return d;
  }

  /// runPlateLoad in a worker thread; this thread polls Python's signals meanwhile.
  py::dict run(const std::string& scenario, const std::string& out, std::optional<int> threads,
               const py::object& progress, bool resume, bool force, double stop_at,
               bool quiet) const {
    const scenarios::PlateLoadConfig cfg = withThreads(threads);
    volatile std::sig_atomic_t interrupt = 0;
    scenarios::PlateLoadRunOptions opt;
    opt.out_dir = out;
    opt.scenarios = parseScenarios(scenario);
    opt.resume = resume;
    opt.force = force;
    opt.stop_at = stop_at;
    opt.progress = quiet ? nullptr : stderr;
    opt.interrupt = &interrupt;
    // A Python error (KeyboardInterrupt included) stops the run like SIGINT and is raised after.
    std::optional<py::error_already_set> py_error;
    if (!progress.is_none())
      opt.on_progress = [&](const scenarios::RunProgress& p) {
        py::gil_scoped_acquire gil;
        if (py_error) return;
        try {
          progress(progressDict(p));
        } catch (py::error_already_set& e) {
          py_error.emplace(std::move(e));
          interrupt = SIGINT;
        }
      };
    scenarios::PlateLoadRunInfo info;
    std::exception_ptr failure;
    {
      py::gil_scoped_release release;
      std::mutex mu;
      std::condition_variable cv;
      bool done = false;
      std::thread worker([&] {
        try {
          info = scenarios::runPlateLoad(cfg, opt);
        } catch (...) {
          failure = std::current_exception();
        }
        const std::lock_guard<std::mutex> lock(mu);
        done = true;
        cv.notify_one();
      });
      std::unique_lock<std::mutex> lock(mu);
      while (!cv.wait_for(lock, std::chrono::milliseconds(50), [&] { return done; })) {
        lock.unlock();
        {
          py::gil_scoped_acquire gil;
          if (!py_error && PyErr_CheckSignals() != 0) {
            py_error.emplace();  // fetches the KeyboardInterrupt (or the handler's error)
            interrupt = SIGINT;
          }
        }
        lock.lock();
      }
      lock.unlock();
      worker.join();
    }
    if (failure) withTranslatedErrors([&] { std::rethrow_exception(failure); });
    if (py_error) {
      if (info.interrupted && !quiet)
        std::fprintf(stderr,
                     "plate-load: interrupted at t = %.6g s; checkpoint written to %s\n"
                     "plate-load: continue with run(..., resume=True)\n",
                     info.interrupted_at, info.checkpoint.c_str());
      throw *py_error;
    }
    return infoDict(info, opt.out_dir);
  }

  std::string toml() const { return scenarios::toToml(m_cfg); }

 private:
  /// The config with threads as plate-load --threads sets it (0: every online core).
  scenarios::PlateLoadConfig withThreads(std::optional<int> threads) const {
    scenarios::PlateLoadConfig c = m_cfg;
    if (threads) {
      if (*threads < 0)
        throw InputError({"threads = " + std::to_string(*threads) +
                          " is invalid: allowed 0 (all cores) or 1..256"});
      c.threads = *threads > 0
                      ? *threads
                      : std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, 256);
    }
    return c;
  }

  scenarios::PlateLoadConfig m_cfg;
};

}  // namespace

void bindPlateLoad(py::module_& m) {
  py::class_<PyPlateLoad>(m, "_PlateLoad")
      .def(py::init<const std::optional<std::string>&, const std::optional<std::string>&,
                    const std::optional<py::dict>&>(),
           py::arg("preset") = py::none(), py::arg("config") = py::none(),
           py::arg("set") = py::none())
      .def("check", &PyPlateLoad::check, py::arg("scenario") = "both",
           py::arg("out") = "out/plate-load", py::arg("threads") = py::none())
      .def("_run", &PyPlateLoad::run, py::arg("scenario"), py::arg("out"), py::arg("threads"),
           py::arg("progress"), py::arg("resume"), py::arg("force"), py::arg("stop_at"),
           py::arg("quiet"))
      .def_property_readonly("toml", &PyPlateLoad::toml,
                             "the configuration as config.toml writes it");
}

}  // namespace subgrade::python
