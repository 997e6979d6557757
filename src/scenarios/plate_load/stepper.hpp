#pragma once
/// Stepping a plate-load simulation to a target step, with progress lines (rate, ETA) and a stop on
/// bad health, on an interrupt or when a scenario running beside it failed.
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/error.hpp"
#include "scenarios/plate_load/plate_load.hpp"

namespace subgrade::scenarios {

/// The wall clock of the progress lines and the performance figures.
using Clock = std::chrono::steady_clock;

/// The step index of simulated time t [s] at step dt [s] (nearest).
inline long stepIndex(double t, double dt) { return std::lround(t / dt); }

/// A duration [s] as "5s", "3m07s" or "2h05m"; "?" if negative or not finite.
std::string formatDuration(double s);

/// Steps a simulation to a target step count, reporting progress and stopping on bad health.
class Stepper {
 public:
  /// Steps sim (cfg gives the progress interval); progress lines to `progress` (nullptr: none)
  /// labelled `label`; stops when *interrupt or *abort is raised (either may be nullptr).
  Stepper(PlateLoadSimulation& sim, const PlateLoadConfig& cfg, std::FILE* progress,
          std::string label, const volatile std::sig_atomic_t* interrupt,
          const std::atomic<bool>* abort = nullptr)
      : m_sim(sim),
        m_cfg(cfg),
        m_progress(progress),
        m_label(std::move(label)),
        m_interrupt(interrupt),
        m_abort(abort) {}

  /// Runs until world step count == target, calling on_step after each step. Returns false if
  /// the interrupt flag stopped it earlier (after a complete step and its on_step).
  template <class OnStep>
  bool runTo(long target, const char* phase, OnStep&& on_step) {
    const auto t0 = Clock::now();
    auto last = t0;
    const long start = m_sim.world().stepCount();
    for (long s = start; s < target; ++s) {
      if ((m_interrupt && *m_interrupt) || (m_abort && m_abort->load(std::memory_order_relaxed)))
        return false;
      const world::StepReport r = m_sim.step();
      if (!r.ok())
        throw std::runtime_error("[" + m_label + "] " + phase +
                                 ": the run became unhealthy at t = " +
                                 formatValue(m_sim.world().forceTime()) + " s: " + r.message);
      on_step();
      ++m_steps;
      if (m_progress && ((s - start) & 63) == 0) {
        const auto now = Clock::now();
        const double since = std::chrono::duration<double>(now - last).count();
        if (since >= m_cfg.progress_interval) {
          last = now;
          const double el = std::chrono::duration<double>(now - t0).count();
          const double done = static_cast<double>(s + 1 - start);
          const double rate = done / el;
          std::fprintf(
              m_progress,
              "plate-load: [%s] %s t = %.4f s (to %.3f s), %.3g particle-steps/s, ETA %s\n",
              m_label.c_str(), phase, m_sim.world().time(),
              static_cast<double>(target) * m_sim.dt(), rate * m_sim.particleCount(),
              formatDuration(static_cast<double>(target - s - 1) / rate).c_str());
        }
      }
    }
    if (m_progress && target > start) {
      const double el = std::chrono::duration<double>(Clock::now() - t0).count();
      std::fprintf(
          m_progress,
          "plate-load: [%s] %s done: %ld steps in %.1f s, %.3g particle-steps/s, %d contacts\n",
          m_label.c_str(), phase, target - start, el,
          static_cast<double>(target - start) * m_sim.particleCount() / el,
          m_sim.world().activeContactCount());
    }
    return true;
  }
  /// Steps taken by this stepper so far [-].
  long steps() const { return m_steps; }

 private:
  PlateLoadSimulation& m_sim;
  const PlateLoadConfig& m_cfg;
  std::FILE* m_progress;
  std::string m_label;
  const volatile std::sig_atomic_t* m_interrupt;
  const std::atomic<bool>* m_abort;  // set when a scenario running beside this one failed
  long m_steps = 0;
};

}  // namespace subgrade::scenarios
