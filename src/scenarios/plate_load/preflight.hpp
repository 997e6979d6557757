#pragma once
/// The checks made before a plate-load run writes anything: the input (config, --stop-at, time
/// step, plate mesh, scene, step count), then the specimen to reuse and the result folder.
#include <filesystem>
#include <string>

#include "core/mesh.hpp"
#include "io/checkpoint.hpp"
#include "scenarios/plate_load/config.hpp"
#include "scenarios/plate_load/output_folder.hpp"
#include "scenarios/plate_load/run.hpp"

namespace subgrade::scenarios {

/// At most this many steps in a run: ~1e6 particle-steps/s make 1e9 steps of a few hundred
/// particles last days, and step indices stay far inside a long.
inline constexpr double kMaxSteps = 1e9;

/// A run's input, checked.
struct CheckedInput {
  PlateLoadConfig cfg;       ///< as given, with the plate mesh by its canonical path when it exists
  TriangleMesh mesh;         ///< the plate mesh, loaded
  int particles = 0;         ///< particles of the scene built from cfg [-]
  double dt = 0.0;           ///< the time step of that scene [s]
  double dt_rayleigh = 0.0;  ///< its Rayleigh time step [s]
};

/// Validates cfg and opt.stop_at (every problem at once), the time step (timeStepProblems), loads
/// the plate mesh, builds the scene once and bounds its step count by kMaxSteps. Throws
/// InputError / IoError; writes nothing.
CheckedInput checkInput(const PlateLoadConfig& cfg, const PlateLoadRunOptions& opt);

/// Where a run's specimen comes from and what its folder holds.
struct CheckedFolder {
  std::string fp;           ///< trajectoryFingerprint of the config: the key of the checkpoints
  std::string specimen_fp;  ///< specimenFingerprint of the config: the key of settled.ckpt
  io::Checkpoint settled;   ///< the specimen to reuse when specimen_from is set
  std::filesystem::path
      specimen_from;  ///< the settled.ckpt to reuse (opt.specimen or out_dir's); empty: settle
  OutputFolder folder = OutputFolder::Fresh;  ///< what out_dir holds
};

/// Checks opt.specimen (it must hold this specimen), out_dir (inspectOutputFolder) and out_dir's
/// settled.ckpt (reused if it holds this specimen; another specimen there is refused in a folder
/// without config.toml unless opt.force). cfg as checkInput returned it. Throws InputError /
/// IoError; reads only.
CheckedFolder checkFolder(const PlateLoadConfig& cfg, const PlateLoadRunOptions& opt);

}  // namespace subgrade::scenarios
