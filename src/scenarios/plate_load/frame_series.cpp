// The ParaView series of a plate-load phase.
#include "scenarios/plate_load/frame_series.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <system_error>
#include <utility>

namespace fs = std::filesystem;

namespace subgrade::scenarios {

FrameSeries::FrameSeries(fs::path dir, double interval, double dt, long first_step)
    : m_dir(std::move(dir)),
      m_every(interval > 0.0 ? std::max(1L, std::lround(interval / dt)) : 0),
      m_first(first_step) {}

void FrameSeries::reset() {
  if (m_every == 0) return;
  std::error_code ec;
  fs::remove_all(m_dir / "frames", ec);
  for (const char* k : kKinds) fs::remove(m_dir / (std::string(k) + ".pvd"), ec);
}

void FrameSeries::resumeBefore(double t, double dt) {
  if (m_every == 0) return;
  for (int k = 0; k < 3; ++k) {
    const fs::path pvd = m_dir / (std::string(kKinds[k]) + ".pvd");
    if (!fs::exists(pvd)) continue;
    for (const io::PvdEntry& e : io::readPvd(pvd))
      if (e.time < t - 0.5 * dt) m_entries[k].push_back(e);
  }
}

void FrameSeries::onStep(const PlateLoadSimulation& sim) {
  const long n = sim.world().stepCount() - 1 - m_first;
  if (m_every > 0 && n >= 0 && n % m_every == 0) write(sim, static_cast<int>(n / m_every));
}

void FrameSeries::finish(const PlateLoadSimulation& sim) {
  const long n = sim.world().stepCount() - 1 - m_first;
  if (m_every > 0 && n % m_every != 0) write(sim, static_cast<int>(n / m_every + 1));
}

void FrameSeries::write(const PlateLoadSimulation& sim, int index) {
  const auto files = sim.writeFrame(m_dir, index);
  const double t = sim.world().forceTime();
  const std::string* names[3] = {&files.particles, &files.tiles, &files.plate};
  for (int k = 0; k < 3; ++k) {
    if (names[k]->empty()) continue;
    m_entries[k].push_back({t, *names[k]});
    io::writePvd(m_dir / (std::string(kKinds[k]) + ".pvd"), m_entries[k]);
  }
}

}  // namespace subgrade::scenarios
