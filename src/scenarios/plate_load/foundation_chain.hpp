#pragma once
/// The plate test's Kelvin-chain foundation (foundation.model = "kelvin_chain"): checking its
/// keys and describing its per-tile parameters in summary.json. Internal to scenarios/plate_load.
#include <string>
#include <vector>

#include "scenarios/plate_load/config.hpp"

namespace subgrade::scenarios {

/// Every problem with foundation.model and, for "kelvin_chain", its chain_* keys (one line each
/// naming the key, its value and what is allowed); empty: valid.
std::vector<std::string> validateFoundationModel(const PlateLoadConfig& c);

/// summary.json's foundation.tile_supports block for a Kelvin-chain foundation (JSON text): the
/// model, the per-tile k0 [N/m], c0 [N s/m], k_i [N/m], c_i [N s/m] and the bedding forms.
std::string kelvinChainSupportsJson(const PlateLoadConfig& c);

}  // namespace subgrade::scenarios
