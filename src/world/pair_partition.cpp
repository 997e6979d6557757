#include "world/pair_partition.hpp"

#include <algorithm>

namespace subgrade::world {

void PairPartition::cut(int npi, int threads, int parallel_threshold) {
  // Chunks of the pair loop (one per thread, contiguous) and the chunk that owns each body's sums.
  // The cuts share the cost measured since the last rebuild equally: the old list's cost is taken
  // as uniform within each of its chunks, its cumulative cost inverted at equal fractions, and the
  // cut placed at the same fraction of the new list (consecutive lists cover the same bodies in
  // the same order). The first list, or one after a change of size or thread count, is cut into
  // equal pair counts. A pair's cost depends on where it is (the settled bottom of a bed touches,
  // the falling top does not) and on the core that runs it; equal counts left the loose 14k
  // scene's two tasks at 1.09 / 0.90 ms.
  const int chunks = (threads <= 1 || npi < parallel_threshold) ? 1 : threads;
  const int old_chunks = chunkCount();
  double measured = 0.0;
  if (old_chunks == chunks && static_cast<int>(m_chunk_seconds.size()) == chunks)
    for (const double t : m_chunk_seconds) measured += t;
  if (chunks > 1 && measured > 0.0 && m_chunk_begin[chunks] > 0) {
    const double old_n = m_chunk_begin[chunks];
    m_cuts.assign(static_cast<size_t>(chunks) + 1, 0);
    int c = 0;
    double before = 0.0;  // measured cost of the old chunks below c
    for (int k = 1; k < chunks; ++k) {
      const double target = measured * k / chunks;
      while (c < chunks - 1 && before + m_chunk_seconds[c] < target) before += m_chunk_seconds[c++];
      const double len = m_chunk_begin[c + 1] - m_chunk_begin[c];
      const double in = m_chunk_seconds[c] > 0.0 ? (target - before) / m_chunk_seconds[c] : 0.5;
      const double at =
          (m_chunk_begin[c] + std::clamp(in, 0.0, 1.0) * len) / old_n;  // fraction of the old list
      m_cuts[k] = std::clamp(static_cast<int>(at * npi), m_cuts[k - 1], npi);
    }
    m_cuts[chunks] = npi;
    m_chunk_begin.assign(m_cuts.begin(), m_cuts.end());
  } else {
    m_chunk_begin.resize(static_cast<size_t>(chunks) + 1);
    for (int c = 0; c <= chunks; ++c)
      m_chunk_begin[c] = static_cast<int>(static_cast<long long>(npi) * c / chunks);
  }
  m_chunk_seconds.assign(static_cast<size_t>(chunks), 0.0);
}

void PairPartition::assignBodies(const CandidateList& list, int n) {
  const std::vector<int>& inc_start = list.incStart();
  const std::vector<int>& inc = list.incPair();
  // A body's incidence list is sorted by pair: its pairs lie in one chunk iff its first and last
  // do.
  const auto chunk_of_pair = [&](int k) {
    return static_cast<int>(
        std::upper_bound(m_chunk_begin.begin() + 1, m_chunk_begin.end() - 1, k) -
        (m_chunk_begin.begin() + 1));
  };
  m_chunk_of.resize(static_cast<size_t>(n));
  // A body whose pairs span chunks: the chunk of its first pair sums those of its pairs it holds
  // in place (its sum starts from zero, in pair order), and the gather goes on from there with the
  // pairs of the later chunks, in pair order: the same sequence of additions as one thread's.
  m_spanning.clear();
  m_span_from.clear();
  for (int i = 0; i < n; ++i) {
    const int e0 = inc_start[i], e1 = inc_start[i + 1];
    if (e0 == e1) {
      m_chunk_of[i] = kNoChunk;
      continue;
    }
    const int c0 = chunk_of_pair(inc[e0]);
    m_chunk_of[i] = c0;
    if (c0 == chunk_of_pair(inc[e1 - 1])) continue;
    const int later = m_chunk_begin[c0 + 1];  // the first pair beyond its first chunk
    m_spanning.push_back(i);
    m_span_from.push_back(static_cast<int>(
        std::lower_bound(inc.begin() + e0, inc.begin() + e1, later) - inc.begin()));
  }
}

}  // namespace subgrade::world
