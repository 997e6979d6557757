#pragma once
/// Fitting a Burgers element or a generalized Kelvin chain to a creep curve (displacement against
/// time under a constant load, or under a piecewise-linear load history by Boltzmann
/// superposition of J over the load increments) by least squares on the creep compliance
///   J(t) = 1/k0 + t/c0 + sum_i (1 - exp(-t/tau_i)) / k_i,   tau_i = c_i / k_i,
/// either on fixed log-spaced retardation times (linear least squares) or on free ones
/// (Levenberg-Marquardt from that linear start). No Bullet, no I/O beyond the CSV reader.
#include <filesystem>
#include <string>
#include <vector>

#include "rheology/kelvin_chain.hpp"

namespace subgrade::rheology {

/// A creep test: times [s], displacements [m] under a constant load [N] applied at t = 0.
struct CreepData {
  std::vector<double> t;  ///< [s], strictly increasing, >= 0
  std::vector<double> u;  ///< [m], positive in the direction of the load
  double load = 0.0;      ///< [N], non-zero (a load history: its first sample)
  /// A load history: the load at each sample [N], linear between samples and zero before the
  /// first (a step there if F[0] != 0); empty: the constant `load` from t = 0.
  std::vector<double> F;
};

/// Reads a CSV with the header t_s,displacement_m,load_N (SI) and one row per sample. Throws
/// InputError listing every problem (unknown header, malformed or non-finite value, t not
/// strictly increasing, fewer rows than needed, a load that is zero or not constant).
/// With load_history, the load column is a history instead (any values, not all zero): the
/// fit then superposes the creep compliance over its piecewise-linear increments.
CreepData readCreepCsv(const std::filesystem::path& file, bool load_history = false);

/// What to fit.
struct CreepFitOptions {
  int units = 1;           ///< Kelvin-Voigt units N, 1..kMaxKelvinUnits [-]
  bool maxwell = true;     ///< fit the Maxwell dashpot c0 (false: c0 off) [-]
  bool free_times = true;  ///< Levenberg-Marquardt on the retardation times too [-]
};

/// The fitted chain with the standard errors of its parameters (from the residual variance and
/// the inverse normal matrix of the final linearisation).
struct CreepFit {
  KelvinChainParams params;        ///< [N/m, N s/m]
  double se_k0 = 0.0;              ///< [N/m]
  double se_c0 = 0.0;              ///< [N s/m] (0 when c0 is off)
  std::vector<double> se_k, se_c;  ///< per unit [N/m], [N s/m]
  std::vector<double> u_fit;       ///< fitted displacement at each sample [m]
  double rms_residual = 0.0;       ///< root mean square of u - u_fit [m]
  int iterations = 0;              ///< Levenberg-Marquardt iterations (0: linear fit only) [-]
  /// Parameters the data do not determine, one line each: a unit that carries almost none of
  /// the compliance at the last sample (below kNegligibleShare), or a parameter whose standard
  /// error exceeds its value. The fit stands; fewer units (or no Maxwell dashpot) would do.
  std::vector<std::string> warnings;
};

/// A unit carrying less than this share of the fitted compliance at the last sample [-].
inline constexpr double kNegligibleShare = 1e-4;

/// Every problem with the options and data sizes (empty: fit can run).
std::vector<std::string> validate(const CreepFitOptions& o, const CreepData& d);

/// Fits the chain; throws InputError if validate() finds problems or the fit has no positive
/// solution (a compliance term that comes out negative).
CreepFit fitCreep(const CreepData& data, const CreepFitOptions& options);

}  // namespace subgrade::rheology
