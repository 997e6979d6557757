#pragma once
/// The job list of a sweep: which rows share a settled specimen, and the order the rows run in.
#include <cstddef>
#include <string>
#include <vector>

#include "scenarios/sweep/sweep_table.hpp"

namespace subgrade::scenarios::sweep {

/// Rows whose configurations have the same specimen fingerprint: one specimen, deposited once.
struct SpecimenGroup {
  std::string fingerprint;   ///< specimenFingerprint of the rows (16 hex digits)
  std::vector<size_t> rows;  ///< indices into SweepTable::rows, in table order
};

/// The specimen groups, in the order of their first row in the table.
std::vector<SpecimenGroup> specimenGroups(const SweepTable& t);

/// The order the rows run in (indices into SweepTable::rows): the first row of each specimen
/// group first, in table order, so that every specimen is being deposited before any row waits
/// on one; then the other rows in table order.
std::vector<size_t> jobOrder(const SweepTable& t);

/// Rows that differ only in particles.seed (and description): the ensembles, in the order of
/// their first row; a row without a seed column forms its group with identical rows only.
std::vector<std::vector<size_t>> ensembleGroups(const SweepTable& t);

}  // namespace subgrade::scenarios::sweep
