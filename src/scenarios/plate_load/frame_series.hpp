#pragma once
/// The ParaView series of a plate-load phase (settling, or one scenario): its frames and .pvd
/// files.
#include <filesystem>
#include <vector>

#include "io/vtk_xml.hpp"
#include "scenarios/plate_load/plate_load.hpp"

namespace subgrade::scenarios {

/// Ticks off the frames of a ParaView series: a frame every `interval` of simulated time from
/// first_step on (force times first_step dt + k interval), one .pvd per object rewritten
/// (atomically) after each frame, so a killed run leaves a series readable to its last frame.
class FrameSeries {
 public:
  /// A series in dir, a frame every `interval` [s] (0 = none) of steps of dt [s] from first_step
  /// on.
  FrameSeries(std::filesystem::path dir, double interval, double dt, long first_step);

  /// Starts afresh: removes the frames and collections of an earlier run in dir.
  void reset();
  /// Continues a resumed run: keeps the frames listed before simulated time t [s] (later ones were
  /// written after the checkpoint and will be written again, identically); dt [s].
  void resumeBefore(double t, double dt);
  /// After a step: a frame if its force time is on the grid.
  void onStep(const PlateLoadSimulation& sim);
  /// At the end of a run: a last frame of the final state if the grid missed it.
  void finish(const PlateLoadSimulation& sim);

 private:
  static constexpr const char* kKinds[3] = {"particles", "tiles", "plate"};
  void write(const PlateLoadSimulation& sim, int index);
  std::filesystem::path m_dir;
  long m_every, m_first;
  std::vector<io::PvdEntry> m_entries[3];
};

}  // namespace subgrade::scenarios
