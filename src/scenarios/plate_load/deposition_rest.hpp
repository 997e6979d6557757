#pragma once
/// The deposition's rest criterion (particles.settle_until = "rest"): the layer's kinetic energy
/// and unbalanced force checked every rest_check_interval after rest_min_time, the log of those
/// checks (deposition.csv) and how the deposition ended, kept with the specimen.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/checkpoint.hpp"
#include "scenarios/plate_load/config.hpp"

namespace subgrade::scenarios {

class PlateLoadSimulation;

/// The depositing layer at one check, at forceTime().
struct RestSample {
  double t = 0.0;                      ///< forceTime() [s]
  double kinetic_translational = 0.0;  ///< of the particles [J]
  double kinetic_rotational = 0.0;     ///< of the particles, I = 2/5 m r^2 [J]
  double kinetic_ratio = 0.0;          ///< (translational + rotational) / sum(m g r) [-]
  double unbalanced_mean = 0.0;        ///< mean |net force| / mean |contact force| [-]
  double unbalanced_max = 0.0;         ///< largest |net force| / mean |contact force| [-]
  double layer_top = 0.0;              ///< top of the highest particle above the tiles [m]
  double thickness = 0.0;              ///< measureLayer's mean top surface [m]
  double porosity = 0.0;               ///< measureLayer's porosity [-]
  double coordination = 0.0;           ///< measureLayer's coordination number [-]
};

/// Samples the layer of a simulation without a plate (the particles are its last bodies). Not
/// for the step loop: measureLayer allocates.
RestSample sampleRest(const PlateLoadSimulation& sim);

/// Whether sample s meets both thresholds of cfg (strictly below each: a zero threshold never
/// holds, so the checks are only logged).
bool atRest(const PlateLoadConfig& cfg, const RestSample& s);

/// The step count of the checks: every rest_check_interval from 0, the first at or after
/// rest_min_time, none at or after t_plate's step (a check at step n samples the state after n
/// steps). Depends on the step count only, so a resumed run checks where a straight one does.
struct RestSchedule {
  long every = 1;  ///< steps between checks [-]
  long first = 0;  ///< step of the first check [-]
  long last = 0;   ///< t_plate's step: checks before it only [-]
  /// The first check step > n, or `last` if none is left.
  long nextAfter(long n) const;
};
RestSchedule restSchedule(const PlateLoadConfig& cfg, double dt);

/// How the deposition ended, for the progress line, summary.json and the specimen.
struct DepositionEnd {
  bool rest_mode = false;  ///< settle_until = "rest"
  bool at_rest = false;    ///< the criterion held before t_plate
  long end_step = 0;       ///< step count at the end of the deposition [-]
  long plate_step = 0;     ///< t_plate's step [-]
  double end_time = 0.0;   ///< simulated time the deposition ended [s]
  RestSample last;         ///< the last check (the one that held when at_rest)
  /// In words: "at rest at t = ... s (kinetic ... < ..., unbalanced ... < ...)" or "t_plate".
  std::string reason(const PlateLoadConfig& cfg) const;
  long stepsSaved() const { return plate_step - end_step; }  ///< [-]
};

/// The checks so far (rows of deposition.csv), kept in the settling checkpoints.
using RestLog = std::vector<RestSample>;

/// Adds the log and the end to a checkpoint's scalars (names deposition_*), and reads them back.
void addDepositionScalars(io::Checkpoint& c, const RestLog& log, const DepositionEnd* end);
RestLog restLogOf(const io::Checkpoint& c);
/// The end stored by addDepositionScalars, if any.
std::optional<DepositionEnd> depositionEndOf(const io::Checkpoint& c);

/// Writes file (deposition.csv: one row per check, SI suffixes) atomically.
void writeRestLog(const std::filesystem::path& file, const PlateLoadConfig& cfg,
                  const RestLog& log);

}  // namespace subgrade::scenarios
