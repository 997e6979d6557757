#include "world/candidate_list.hpp"

#include <algorithm>

#include "core/parallel.hpp"

namespace subgrade::world {

void CandidateList::rebuild(const BodyStore& bodies, const ContactModelTable& models,
                            double verlet_distance, int threads, int parallel_threshold) {
  sortBroadphasePairs(bodies);
  filterSorted(bodies, models, verlet_distance, threads, parallel_threshold);
  mergeHistories(threads, parallel_threshold);
  buildIncidence(bodies.size());
}

void CandidateList::sortBroadphasePairs(const BodyStore& bodies) {
  const int n = bodies.size();
  // Canonical order: a non-sphere is always body a. Then sorted by (a, b), the order of the pair
  // loop, in O(pairs): a counting sort by a, then each body's few pairs by b (keys are unique, so
  // the order is the one a full sort would give; the sort by b is done with the filter). The
  // filter then reads body a's data in id order and b's nearby: a cache-friendly pass.
  m_bucket.assign(static_cast<size_t>(n) + 1, 0);
  for (auto& [a, b] : m_broadphase) {
    if (bodies.kind[a] == ShapeKind::Sphere && bodies.kind[b] != ShapeKind::Sphere) std::swap(a, b);
    ++m_bucket[a + 1];
  }
  for (int i = 0; i < n; ++i) m_bucket[i + 1] += m_bucket[i];
  m_sorted.resize(m_broadphase.size());
  m_sort_fill.assign(m_bucket.begin(), m_bucket.end() - 1);
  for (const auto& p : m_broadphase) m_sorted[m_sort_fill[p.first]++] = p;
}

void CandidateList::filterSorted(const BodyStore& bodies, const ContactModelTable& models,
                                 double verlet_distance, int threads, int parallel_threshold) {
  const int n = bodies.size();
  // Pairs without a contact model are dropped, and so are pairs of two immovable bodies.
  const auto keep = [&](BodyId a, BodyId b) {
    if (!models.interacts(bodies.material[a], bodies.material[b])) return false;
    if (bodies.inv_mass[a] == 0.0 && bodies.inv_mass[b] == 0.0 &&
        bodies.inv_inertia_body[a].isZero() && bodies.inv_inertia_body[b].isZero())
      return false;
    // Two spheres whose surfaces are a skin or more apart cannot touch before the next rebuild:
    // each moves at most half a skin first. The broadphase's padded boxes also pair their
    // corners (about 30 % of a dense bed's candidates never touch); a Verlet list keeps only the
    // pairs within the skin. The 1 % margin covers the rounding of the two tests.
    if (bodies.kind[a] == ShapeKind::Sphere && bodies.kind[b] == ShapeKind::Sphere) {
      const double reach = bodies.radius[a] + bodies.radius[b] + 1.01 * verlet_distance;
      return (bodies.pos[b] - bodies.pos[a]).squaredNorm() < reach * reach;
    }
    return true;
  };
  // Per body a, in parallel: its pairs sorted by b and the filter's verdicts; then the kept ones
  // in order.
  m_keep.resize(m_sorted.size());
  parallelFor(n, threads, parallel_threshold, [&](int i) {
    const auto first = m_sorted.begin() + m_bucket[i], last = m_sorted.begin() + m_bucket[i + 1];
    if (last - first > 1)
      std::sort(first, last, [](const auto& p, const auto& q) { return p.second < q.second; });
    for (int k = m_bucket[i]; k < m_bucket[i + 1]; ++k)
      m_keep[k] = keep(m_sorted[k].first, m_sorted[k].second) ? 1 : 0;
  });
  m_kept.clear();
  for (size_t k = 0; k < m_sorted.size(); ++k)
    if (m_keep[k]) m_kept.push_back(m_sorted[k]);
}

void CandidateList::mergeHistories(int threads, int parallel_threshold) {
  // Carry the history and the touch flag of pairs that stay candidates (both lists sorted by key).
  std::swap(m_pairs, m_pairs_old);
  std::swap(m_touch, m_touch_old);
  const size_t nc = m_kept.size();
  m_pairs.resize(nc);
  m_touch.resize(nc);
  // A merge of the two sorted lists, cut into one contiguous part per thread (each part finds
  // its start in the old list by bisection).
  const auto merge = [&](size_t k0, size_t k1) {
    if (k0 >= k1) return;
    const std::uint64_t key0 = pairKey(m_kept[k0].first, m_kept[k0].second);
    size_t j = static_cast<size_t>(std::lower_bound(m_pairs_old.begin(), m_pairs_old.end(), key0,
                                                    [](const CandidatePair& p, std::uint64_t key) {
                                                      return pairKey(p.a, p.b) < key;
                                                    }) -
                                   m_pairs_old.begin());
    for (size_t k = k0; k < k1; ++k) {
      const auto [a, b] = m_kept[k];
      const std::uint64_t key = pairKey(a, b);
      while (j < m_pairs_old.size() && pairKey(m_pairs_old[j].a, m_pairs_old[j].b) < key) ++j;
      m_pairs[k].a = a;
      m_pairs[k].b = b;
      const bool kept =
          j < m_pairs_old.size() && pairKey(m_pairs_old[j].a, m_pairs_old[j].b) == key;
      m_pairs[k].history = kept ? m_pairs_old[j].history : rheology::ContactHistory{};
      m_touch[k] = kept ? m_touch_old[j] : 0;
    }
  };
  const int parts = static_cast<int>(nc) >= parallel_threshold ? threads : 1;
  parallelFor(parts, parts, 1, [&](int t) { merge(nc * t / parts, nc * (t + 1) / parts); });
}

void CandidateList::buildIncidence(int n) {
  const size_t np = m_pairs.size();
  // Incidence lists (CSR) so each body gathers its own pair forces: no atomics, and the sums
  // are in a fixed order, hence bitwise reproducible for any thread count.
  m_inc_start.assign(static_cast<size_t>(n) + 1, 0);
  for (const auto& p : m_pairs) {
    ++m_inc_start[p.a + 1];
    ++m_inc_start[p.b + 1];
  }
  for (int i = 0; i < n; ++i) m_inc_start[i + 1] += m_inc_start[i];
  m_inc.resize(2 * np);
  m_inc_is_b.resize(2 * np);
  m_inc_fill.assign(m_inc_start.begin(), m_inc_start.end() - 1);
  for (size_t k = 0; k < np; ++k) {
    const int ia = m_inc_fill[m_pairs[k].a]++, ib = m_inc_fill[m_pairs[k].b]++;
    m_inc[ia] = static_cast<int>(k);
    m_inc_is_b[ia] = 0;
    m_inc[ib] = static_cast<int>(k);
    m_inc_is_b[ib] = 1;
  }
}

}  // namespace subgrade::world
