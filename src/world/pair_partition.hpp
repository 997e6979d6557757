#pragma once
/// The partition of the candidate list for the parallel pair loop.
///
/// Why chunks: the pair loop runs one task per thread over a contiguous chunk of the candidate
/// list (sorted by pair), and a pair's loads go straight onto each of its bodies whose first pair
/// lies in that chunk (the body's owner chunk), in ascending pair order. No atomics, no per-thread
/// force arrays to sum.
///
/// Why results do not depend on the thread count: a body's incidence list is sorted by pair, so
/// its owner chunk adds its pairs in the order one thread would. For the few bodies whose pairs
/// span chunks (the spanning bodies: walls, and the spheres along a chunk boundary), the owner
/// chunk begins the sum in place and the gather goes on with the pairs of the later chunks, in
/// pair order: the same sequence of additions as one thread's, hence bitwise the same sums for any
/// thread count. Where the cuts fall changes which task adds a body's loads, never the order of
/// its sums: results depend neither on the chunks nor on the timing that places them.
#include <vector>

#include "world/candidate_list.hpp"

namespace subgrade::world {

class PairPartition {
 public:
  /// chunkOf() of a body without pairs.
  static constexpr int kNoChunk = -2;

  /// Cuts [0, pair_count) into one chunk per thread (one when serial or below
  /// parallel_threshold pairs), sharing the cost measured since the last cut equally; resets the
  /// measurement.
  void cut(int pair_count, int threads, int parallel_threshold);
  /// Per body, the chunk of its first pair (its owner) and the bodies whose pairs span chunks,
  /// from the incidence lists of the list the chunks were cut for.
  void assignBodies(const CandidateList& list, int n_bodies);

  /// Number of chunks [-] (0 before the first cut).
  int chunkCount() const { return static_cast<int>(m_chunk_begin.size()) - 1; }
  /// Chunk c is pairs [chunkBegin(c), chunkBegin(c + 1)).
  int chunkBegin(int c) const { return m_chunk_begin[c]; }
  /// The chunk whose task sums body i's loads in place: that of its first pair (kNoChunk: none).
  int chunkOf(BodyId i) const { return m_chunk_of[i]; }
  /// Adds wall time [s] to chunk c's measured cost (from chunk c's own task only).
  void addChunkSeconds(int c, double seconds) { m_chunk_seconds[c] += seconds; }
  /// The bodies whose pairs span chunks, ascending: the gather splits them evenly.
  const std::vector<int>& spanning() const { return m_spanning; }
  /// Per spanning body (same index), its first incidence entry beyond its owner chunk.
  const std::vector<int>& spanFrom() const { return m_span_from; }

 private:
  // Pair-loop chunks [m_chunk_begin[c], m_chunk_begin[c+1]); no chunk before the first cut.
  std::vector<int> m_chunk_begin{0, 0};
  // Wall time each chunk's task took since the last cut [s]: the next cut shares it equally.
  std::vector<double> m_chunk_seconds;
  std::vector<int> m_cuts;  // the new cuts while they are computed from the old ones
  std::vector<int> m_chunk_of;
  std::vector<int> m_spanning;
  std::vector<int> m_span_from;
};

}  // namespace subgrade::world
