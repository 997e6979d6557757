// The Kelvin-chain foundation of the plate test: its parameters per tile, their checks and their
// summary.
#include "scenarios/plate_load/foundation_chain.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "scenarios/plate_load/config_keys.hpp"

namespace subgrade::scenarios {

namespace {

// A bedding form times the area where set, else the per-tile value (a negative dashpot stays so).
double pick(double per_tile, double form, double area) {
  return std::isnan(form) ? per_tile : form * area;
}

std::vector<double> pickAll(const std::vector<double>& per_tile, const std::vector<double>& forms,
                            double area) {
  if (forms.empty()) return per_tile;
  std::vector<double> v = forms;
  for (double& x : v) x *= area;
  return v;
}

std::string fail(const std::string& key, const std::string& value, const std::string& allowed) {
  return key + " " + detail::unitOf(key) + " = " + value + " is invalid: allowed " + allowed;
}

bool springOk(double v) { return v > 0.0 && std::isfinite(v); }
bool dashpotOk(double v) { return std::isfinite(v) && v != 0.0; }

// The checks on one array key: 1..kMaxKelvinUnits numbers, each spring or dashpot valid; returns
// whether it passed.
bool checkArray(std::vector<std::string>& out, const std::string& key, const std::vector<double>& v,
                bool dashpot) {
  const std::string text = detail::tomlArray(v);
  if (v.empty() || v.size() > static_cast<std::size_t>(rheology::kMaxKelvinUnits)) {
    out.push_back(fail(key, text,
                       "an array of 1 to " + std::to_string(rheology::kMaxKelvinUnits) +
                           " numbers (one per Kelvin-Voigt unit)"));
    return false;
  }
  for (double x : v)
    if (dashpot ? !dashpotOk(x) : !springOk(x)) {
      out.push_back(
          fail(key, text,
               dashpot ? "finite numbers, > 0 (unit on) or < 0 (unit off)" : "finite numbers > 0"));
      return false;
    }
  return true;
}

}  // namespace

bool usesKelvinChain(const PlateLoadConfig& c) {
  return c.foundation_model == FoundationModel::KelvinChain;
}

rheology::KelvinChainParams tileChainParams(const PlateLoadConfig& c) {
  const double a = tileTopArea(c);
  rheology::KelvinChainParams p;
  p.k0 = pick(c.chain_k0, c.chain_kb0, a);
  p.c0 = pick(c.chain_c0, c.chain_cb0, a);
  const std::vector<double> k = pickAll(c.chain_k, c.chain_kb, a);
  const std::vector<double> d = pickAll(c.chain_c, c.chain_cb, a);
  for (std::size_t i = 0; i < k.size() && i < d.size(); ++i) p.addUnit(k[i], d[i]);
  return p;
}

std::vector<std::string> validateFoundationModel(const PlateLoadConfig& c) {
  std::vector<std::string> out;
  if (!usesKelvinChain(c)) return out;
  if (c.rotational)
    out.push_back(fail("foundation.rotational", "true",
                       "false with foundation.model = \"kelvin_chain\" (the tilting supports are "
                       "Burgers elements only)"));
  bool ok = true;
  if (std::isnan(c.chain_kb0)) {
    if (!springOk(c.chain_k0)) {
      out.push_back(fail("foundation.chain_k0", formatValue(c.chain_k0), "finite > 0"));
      ok = false;
    }
  } else if (!springOk(c.chain_kb0)) {
    out.push_back(fail("foundation.chain_kb0", formatValue(c.chain_kb0), "finite > 0 or nan"));
    ok = false;
  }
  if (std::isnan(c.chain_cb0) ? !dashpotOk(c.chain_c0) : !dashpotOk(c.chain_cb0)) {
    const bool form = !std::isnan(c.chain_cb0);
    out.push_back(fail(form ? "foundation.chain_cb0" : "foundation.chain_c0",
                       formatValue(form ? c.chain_cb0 : c.chain_c0),
                       "finite > 0 (Maxwell dashpot on) or < 0 (off)"));
    ok = false;
  }
  const bool k_form = !c.chain_kb.empty(), c_form = !c.chain_cb.empty();
  const std::string k_key = k_form ? "foundation.chain_kb" : "foundation.chain_k";
  const std::string c_key = c_form ? "foundation.chain_cb" : "foundation.chain_c";
  const std::vector<double>& k = k_form ? c.chain_kb : c.chain_k;
  const std::vector<double>& d = c_form ? c.chain_cb : c.chain_c;
  const bool k_ok = checkArray(out, k_key, k, false);
  const bool c_ok = checkArray(out, c_key, d, true);
  if (k_ok && c_ok && k.size() != d.size()) {
    out.push_back(fail(c_key, detail::tomlArray(d),
                       "as many numbers as " + k_key + " (" + std::to_string(k.size()) + ", not " +
                           std::to_string(d.size()) + ")"));
    ok = false;
  }
  if (ok && k_ok && c_ok) {
    // What is left: the chain's own limits (time scales) on the per-tile values.
    for (const std::string& p : rheology::validate(tileChainParams(c)))
      out.push_back("foundation (kelvin_chain, per tile): " + p);
  }
  return out;
}

std::string kelvinChainSupportsJson(const PlateLoadConfig& c) {
  const rheology::KelvinChainParams p = tileChainParams(c);
  auto orNull = [](double v) {
    return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v);
  };
  nlohmann::json units = nlohmann::json::array();
  for (int i = 0; i < p.n; ++i)
    units.push_back({{"k_N_per_m", p.k[static_cast<std::size_t>(i)]},
                     {"c_N_s_per_m", p.c[static_cast<std::size_t>(i)]}});
  const nlohmann::json j = {
      {"model", "kelvin_chain"},
      {"tiles", c.tiles_nx * c.tiles_ny},
      {"shared_by_all_tiles", true},
      {"tile_top_area_m2", tileTopArea(c)},
      {"k0_N_per_m", p.k0},
      {"c0_N_s_per_m", p.c0},
      {"units", units},
      {"dashpots", "c0 < 0: the Maxwell dashpot is off; c < 0: that Kelvin-Voigt unit is off"},
      {"from_bedding_forms",
       {{"chain_kb0_N_per_m3", orNull(c.chain_kb0)},
        {"chain_cb0_N_s_per_m3", orNull(c.chain_cb0)},
        {"chain_kb_N_per_m3", c.chain_kb},
        {"chain_cb_N_s_per_m3", c.chain_cb},
        {"note",
         "per-tile value = form x tile_top_area_m2; null or []: the per-tile value was "
         "given (foundation.chain_k0, chain_c0, chain_k, chain_c)"}}}};
  return j.dump();
}

}  // namespace subgrade::scenarios
