#pragma once
/// The checks made before a plate-load run writes anything: the input (config, --stop-at, time
/// step, plate mesh, scene, step count), then the specimen to reuse and the result folder.
#include <filesystem>
#include <string>
#include <vector>

#include "core/mesh.hpp"
#include "io/checkpoint.hpp"
#include "io/packing_file.hpp"
#include "scenarios/plate_load/config.hpp"
#include "scenarios/plate_load/output_folder.hpp"
#include "scenarios/plate_load/run.hpp"

namespace subgrade::scenarios {

/// At most this many steps in a run: ~1e6 particle-steps/s make 1e9 steps of a few hundred
/// particles last days, and step indices stay far inside a long.
inline constexpr double kMaxSteps = 1e9;

/// An imported specimen's spheres checked against the scene of cfg (file: the name in the
/// messages): inside the walls 0..box_size in x and y and not below the tiles' top z = 0, each
/// within the overlap the health check accepts (20 % of its radius, plus 1e-9 m: a resting sphere
/// presses into them), no pair overlapping by more than that limit of the smaller radius (a cell
/// grid, O(N)), every radius in [particles.r_min, particles.r_max]. One line per
/// problem naming the file, the line and the sphere, at most 5 per kind and "and N more".
std::vector<std::string> packingProblems(const io::PackingFile& p, const PlateLoadConfig& cfg,
                                         const std::string& file);

/// The spheres of cfg.packing [m], read (readPackingFileLines) and checked (packingProblems).
/// Throws IoError when it cannot be read, InputError listing its problems.
std::vector<Sphere> loadPacking(const PlateLoadConfig& cfg);

/// Whether a file starts with the checkpoint magic (a settled.ckpt), not a packing file. Throws
/// IoError when it cannot be read.
bool isCheckpointFile(const std::filesystem::path& file);

/// A run's input, checked.
struct CheckedInput {
  PlateLoadConfig cfg;       ///< as given, with the plate mesh by its canonical path when it exists
  TriangleMesh mesh;         ///< the plate mesh, loaded
  int particles = 0;         ///< particles of the scene built from cfg [-]
  double dt = 0.0;           ///< the time step of that scene [s]
  double dt_rayleigh = 0.0;  ///< its Rayleigh time step [s]
  std::string packing_hash;  ///< io::packingHash of particles.packing; empty when depositing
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

/// What a checked run will cost, for --check: the work from the step counts, the wall time at a
/// measured rate, and the disk use of its outputs from sizes per particle and per tile measured
/// on the presets (preflight.cpp says where each number comes from).
struct RunEstimate {
  double settle_steps = 0.0;      ///< steps from 0 to t_ref; 0 when a specimen is reused [-]
  double scenario_steps = 0.0;    ///< steps from t_ref to the end (or --stop-at), each [-]
  int scenarios = 0;              ///< scenarios run [-]
  double particle_steps = 0.0;    ///< particles times every step of the run [-]
  double rate = 0.0;              ///< particle-steps per second assumed [1/s]
  double wall_seconds = 0.0;      ///< particle_steps / rate [s]
  double frames = 0.0;            ///< ParaView frames of every series (particles, tiles, plate) [-]
  double frame_bytes = 0.0;       ///< one frame of the three series [bytes]
  double checkpoint_bytes = 0.0;  ///< one checkpoint (settled.ckpt, checkpoint.ckpt) [bytes]
  double result_bytes = 0.0;      ///< the final CSV and VTK files of every scenario [bytes]
  double total_bytes = 0.0;  ///< frames, settled.ckpt and results at the end of the run [bytes]
  /// During the run: the settling's or each scenario's checkpoint and its .prev on top [bytes].
  double peak_bytes = 0.0;
};

/// The estimate of a run that checkInput and checkFolder passed (in, f) with options opt.
RunEstimate estimateRun(const CheckedInput& in, const CheckedFolder& f,
                        const PlateLoadRunOptions& opt);

}  // namespace subgrade::scenarios
