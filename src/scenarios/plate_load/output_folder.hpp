#pragma once
/// The result folder of a plate-load run: which configuration keys change the trajectory or the
/// settled specimen, the fingerprints that key both, and the check that a run never overwrites the
/// results of another configuration.
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "scenarios/plate_load/config.hpp"
#include "scenarios/plate_load/run.hpp"

namespace subgrade::scenarios {

/// Configuration sections, by name ("output" stands for every "output.*" key).
using ConfigSections = std::span<const std::string_view>;
/// Sections that do not change the trajectory: [output] (threads included: results do not depend
/// on the thread count), so a resumed run may change them.
inline constexpr std::string_view kNotTrajectory[] = {"output"};
/// Sections that do not change the settled specimen: everything that acts from t_ref on.
inline constexpr std::string_view kNotSpecimen[] = {"loading", "foundation", "output"};

/// The configuration that determines the trajectory: the key of the checkpoints and of the folder.
std::string trajectoryFingerprint(const PlateLoadConfig& c);

/// The specimen key of an imported specimen (particles.packing): specimenFingerprint's with the
/// deposition keys (seed, r_min, r_max, layer_thickness, porosity_estimate, deposition_*) and the
/// path replaced by the packing's io::packingHash and the time step they give [-].
std::string importedSpecimenFingerprint(const PlateLoadConfig& cfg,
                                        const std::string& packing_hash);

/// The keys (outside `ignored`) whose values differ: "key = there / here", at most 6 named.
std::string differingKeys(const PlateLoadConfig& there, const PlateLoadConfig& here,
                          ConfigSections ignored);

/// The configuration saved beside a result (DIR/config.toml), or a reason why there is none.
std::optional<PlateLoadConfig> savedConfig(const std::filesystem::path& file, std::string& why);

/// What out_dir holds before a run writes into it.
enum class OutputFolder {
  Fresh,              ///< no config.toml
  SameConfiguration,  ///< the results (or checkpoints) of this configuration
  ReplaceOther,       ///< another configuration's results, to be replaced (--force)
};

/// A run never overwrites the results of another configuration: out_dir's config.toml must have
/// the same trajectory fingerprint, unless opt.force. Reads only; throws InputError (one line).
OutputFolder inspectOutputFolder(const PlateLoadConfig& cfg, const PlateLoadRunOptions& opt);

}  // namespace subgrade::scenarios
