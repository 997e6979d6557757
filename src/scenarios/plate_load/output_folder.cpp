// The result folder's configuration keys: fingerprints, differing keys, the saved config.toml.
#include "scenarios/plate_load/output_folder.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <map>
#include <sstream>
#include <system_error>
#include <vector>

#include "core/error.hpp"
#include "io/packing_file.hpp"
#include "rheology/hertz_mindlin.hpp"

namespace fs = std::filesystem;

namespace subgrade::scenarios {

namespace {

/// "section.key" -> value text, from toToml() ("[section]" lines, "key = value  # [unit] ...").
std::map<std::string, std::string> keyValues(const PlateLoadConfig& c) {
  std::map<std::string, std::string> m;
  std::istringstream in(toToml(c));
  std::string line, section;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (line[0] == '[') {
      section = line.substr(1, line.find(']') - 1);
      continue;
    }
    const auto eq = line.find(" = ");
    if (eq == std::string::npos) continue;
    std::string value = line.substr(eq + 3, line.rfind("  # [") - eq - 3);
    value.erase(value.find_last_not_of(' ') + 1);
    m[section + "." + line.substr(0, eq)] = value;
  }
  return m;
}

}  // namespace

std::string trajectoryFingerprint(const PlateLoadConfig& c) {
  return configFingerprint(withSectionsReset(c, kNotTrajectory));
}

std::string specimenFingerprint(const PlateLoadConfig& cfg) {
  if (cfg.packing.empty()) return configFingerprint(withSectionsReset(cfg, kNotSpecimen));
  return importedSpecimenFingerprint(cfg, io::packingHash(io::readPackingFile(cfg.packing)));
}

std::string importedSpecimenFingerprint(const PlateLoadConfig& cfg,
                                        const std::string& packing_hash) {
  // The spheres replace what deposited them: those keys (and the path) at their defaults.
  PlateLoadConfig c = withSectionsReset(cfg, kNotSpecimen);
  const PlateLoadConfig d{};
  c.r_min = d.r_min;
  c.r_max = d.r_max;
  c.layer_thickness = d.layer_thickness;
  c.porosity_estimate = d.porosity_estimate;
  c.seed = d.seed;
  c.deposition_friction = d.deposition_friction;
  c.deposition_rolling_friction = d.deposition_rolling_friction;
  c.packing.clear();
  // time.dt_fraction scales the Rayleigh step of r_min: the step itself stays in the key.
  const double dt =
      cfg.dt > 0.0 ? cfg.dt
                   : cfg.dt_fraction * rheology::rayleighTimeStep(cfg.r_min, cfg.particles.density,
                                                                  cfg.particles.young,
                                                                  cfg.particles.poisson);
  char text[128];
  std::snprintf(text, sizeof text, " packing %s dt %.17g", packing_hash.c_str(), dt);
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a 64 offset basis
  for (const char ch : configFingerprint(c) + text) {
    h ^= static_cast<unsigned char>(ch);
    h *= 1099511628211ull;  // FNV-1a 64 prime
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

std::string differingKeys(const PlateLoadConfig& there, const PlateLoadConfig& here,
                          ConfigSections ignored) {
  const auto a = keyValues(there), b = keyValues(here);
  std::vector<std::string> diff;
  for (const auto& [key, value] : b) {
    if (inSections(key, ignored)) continue;
    const auto it = a.find(key);
    if (it == a.end() || it->second != value)
      diff.push_back(key + " = " + (it == a.end() ? std::string("?") : it->second) + " there, " +
                     value + " here");
  }
  std::string s;
  for (std::size_t i = 0; i < diff.size() && i < 6; ++i) s += (i ? "; " : "") + diff[i];
  if (diff.size() > 6) s += "; and " + std::to_string(diff.size() - 6) + " more";
  return s.empty() ? "no key differs, but the fingerprints do" : s;
}

std::optional<PlateLoadConfig> savedConfig(const fs::path& file, std::string& why) {
  try {
    PlateLoadConfig c = loadPlateLoadConfig(file);
    std::error_code ec;
    const fs::path mesh = fs::weakly_canonical(c.plate_mesh, ec);
    if (!ec) c.plate_mesh = mesh.string();
    return c;
  } catch (const InputError& e) {
    why = file.string() + " does not read as a configuration of this version (" +
          e.problems().front() + ")";
  } catch (const IoError& e) {
    why = e.what();
  }
  return std::nullopt;
}

OutputFolder inspectOutputFolder(const PlateLoadConfig& cfg, const PlateLoadRunOptions& opt) {
  const fs::path file = opt.out_dir / "config.toml";
  if (!fs::exists(file)) return OutputFolder::Fresh;
  std::string why;
  if (const auto old = savedConfig(file, why)) {
    if (trajectoryFingerprint(*old) == trajectoryFingerprint(cfg))
      return OutputFolder::SameConfiguration;
    why = "differs in " + differingKeys(*old, cfg, kNotTrajectory);
  }
  if (opt.force) {
    if (opt.progress)
      std::fprintf(
          opt.progress,
          "plate-load: --force: replacing the results of another configuration in %s (%s)\n",
          opt.out_dir.c_str(), why.c_str());
    return OutputFolder::ReplaceOther;
  }
  throw InputError(
      {opt.out_dir.string() + " holds the results of another configuration (" + why +
       "); nothing was changed" + (opt.resume ? ", nothing to resume" : "") +
       ": write this run elsewhere with --out NEW_DIR, or replace those results with --force"});
}

}  // namespace subgrade::scenarios
