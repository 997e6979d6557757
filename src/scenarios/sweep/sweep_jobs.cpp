// Specimen groups, the job order and the ensemble groups of a sweep table.
#include "scenarios/sweep/sweep_jobs.hpp"

#include <map>

#include "scenarios/sweep/ensemble.hpp"

namespace subgrade::scenarios::sweep {

std::vector<SpecimenGroup> specimenGroups(const SweepTable& t) {
  std::vector<SpecimenGroup> groups;
  std::map<std::string, size_t> index;
  for (size_t i = 0; i < t.rows.size(); ++i) {
    const auto [it, fresh] = index.emplace(t.rows[i].specimen_fp, groups.size());
    if (fresh) groups.push_back({t.rows[i].specimen_fp, {}});
    groups[it->second].rows.push_back(i);
  }
  return groups;
}

std::vector<size_t> jobOrder(const SweepTable& t) {
  std::vector<size_t> order;
  std::vector<bool> taken(t.rows.size(), false);
  for (const auto& g : specimenGroups(t)) {
    order.push_back(g.rows.front());
    taken[g.rows.front()] = true;
  }
  for (size_t i = 0; i < t.rows.size(); ++i)
    if (!taken[i]) order.push_back(i);
  return order;
}

std::vector<std::vector<size_t>> ensembleGroups(const SweepTable& t) {
  std::vector<std::vector<size_t>> groups;
  std::map<std::vector<std::string>, size_t> index;
  for (size_t i = 0; i < t.rows.size(); ++i) {
    // The group's identity: every value except the description and the seed.
    std::vector<std::string> identity;
    for (size_t c = 0; c < t.columns.size(); ++c) {
      if (static_cast<int>(c) == t.description_column || t.columns[c] == kSeedKey) continue;
      identity.push_back(t.rows[i].values[c]);
    }
    const auto [it, fresh] = index.emplace(identity, groups.size());
    if (fresh) groups.emplace_back();
    groups[it->second].push_back(i);
  }
  return groups;
}

}  // namespace subgrade::scenarios::sweep
