#pragma once
/// The candidate pairs of the pair loop: every pair of bodies that can touch before the next
/// rebuild, sorted by (a, b), with the contact history and touch flag each carries across rebuilds,
/// and the incidence lists (CSR) through which each body finds its own pairs.
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/aligned.hpp"
#include "core/types.hpp"
#include "rheology/contact_types.hpp"
#include "world/body_store.hpp"
#include "world/contact_model.hpp"

namespace subgrade::world {

/// The sort key of pair (a, b): a in the high half, b in the low [-].
inline std::uint64_t pairKey(BodyId a, BodyId b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
         static_cast<std::uint32_t>(b);
}

/// A candidate pair; a non-sphere is always body a.
struct CandidatePair {
  BodyId a, b;
  rheology::ContactHistory history;
};

class CandidateList {
 public:
  using Pairs = std::vector<CandidatePair, CacheAligned<CandidatePair>>;

  /// Where the broadphase writes its pairs before rebuild() (any order, either orientation).
  std::vector<std::pair<BodyId, BodyId>>& broadphasePairs() { return m_broadphase; }
  /// Builds the list from broadphasePairs(): canonical orientation, sorted by (a, b), pairs that
  /// cannot interact or cannot touch within the skin verlet_distance [m] dropped, histories and
  /// touch flags carried over from the previous list, incidence lists rebuilt.
  void rebuild(const BodyStore& bodies, const ContactModelTable& models, double verlet_distance,
               int threads, int parallel_threshold);

  /// Number of candidate pairs [-].
  size_t size() const { return m_pairs.size(); }
  Pairs& pairs() { return m_pairs; }
  const Pairs& pairs() const { return m_pairs; }
  /// Per pair, 1 if it touched at the last evaluation. Carried over rebuilds with the history, so a
  /// pair's history is reset once, when it separates, and untouched pairs cost no writes.
  std::vector<std::uint8_t>& touch() { return m_touch; }
  const std::vector<std::uint8_t>& touch() const { return m_touch; }

  /// Body i's incidence entries are [incStart()[i], incStart()[i + 1]), in ascending pair order.
  const std::vector<int>& incStart() const { return m_inc_start; }
  /// Per incidence entry, the pair it names.
  const std::vector<int>& incPair() const { return m_inc; }
  /// Per incidence entry, 1 if the body is the pair's body b, 0 if body a.
  const std::vector<std::uint8_t>& incIsB() const { return m_inc_is_b; }

 private:
  void sortBroadphasePairs(const BodyStore& bodies);
  void filterSorted(const BodyStore& bodies, const ContactModelTable& models,
                    double verlet_distance, int threads, int parallel_threshold);
  void mergeHistories(int threads, int parallel_threshold);
  void buildIncidence(int n_bodies);

  std::vector<std::pair<BodyId, BodyId>>
      m_broadphase;              // the broadphase's pairs, canonical orientation
  std::vector<int> m_bucket;     // the pairs of body a start at m_bucket[a] in m_sorted
  std::vector<int> m_sort_fill;  // per body a, the counting sort's next slot in m_sorted
  std::vector<std::pair<BodyId, BodyId>> m_sorted;  // the broadphase's pairs, sorted by (a, b)
  std::vector<std::uint8_t> m_keep;                 // the filter's verdict per sorted pair
  std::vector<std::pair<BodyId, BodyId>> m_kept;    // the sorted pairs the filter kept
  Pairs m_pairs, m_pairs_old;  // the list, and the previous one during the merge
  std::vector<std::uint8_t> m_touch, m_touch_old;
  // Incidence (CSR): for body i, pairs m_inc[m_inc_start[i] .. m_inc_start[i+1]), side in
  // m_inc_is_b.
  std::vector<int> m_inc_start, m_inc;
  std::vector<std::uint8_t> m_inc_is_b;
  std::vector<int>
      m_inc_fill;  // per body, the next free incidence entry while the lists are filled
};

}  // namespace subgrade::world
