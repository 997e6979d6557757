#pragma once
/// The pair loop and the gather: per candidate pair, the exact geometry and (if it touches) the
/// contact law, with the loads summed onto the bodies its chunk owns (see pair_partition.hpp);
/// then per body, the rest of its pairs' loads, gravity and its persistent force.
#include <cstddef>
#include <vector>

#include "core/aligned.hpp"
#include "core/types.hpp"
#include "world/body_store.hpp"
#include "world/candidate_list.hpp"
#include "world/contact_geometry.hpp"
#include "world/contact_model.hpp"
#include "world/pair_partition.hpp"

namespace subgrade::world {

namespace bullet {
class CollisionAdapter;
}

class PairLoop {
 public:
  /// Per body, what the pair loop reads, packed (refreshed at the start of every pair loop).
  struct HotBody {
    Vec3 pos;       // [m]
    double radius;  // [m], 0 for non-spheres
    Vec3 vel;       // predicted at the force time [m/s]
    double mass;    // [kg], kInf if immovable
    Vec3 angvel;    // predicted at the force time [rad/s]
    MaterialId material;
    ShapeKind kind;
  };

  /// Sizes the per-pair loads for a rebuilt list of pair_count pairs; the records are stale until
  /// the next run().
  void resize(size_t pair_count);
  /// Forgets the last evaluation (after a restore, until the next run()).
  void invalidate() { m_hot_valid = false; }
  /// Geometry, kinematics, contact law and loads of every candidate pair at the bodies' current
  /// state; sums the loads of each body in its owner chunk, records each chunk's wall time.
  void run(BodyStore& bodies, CandidateList& list, PairPartition& partition,
           const ContactModelTable& models, const bullet::CollisionAdapter& collision, double dt,
           int threads, int parallel_threshold);
  /// Per body: the loads of its pairs beyond its owner chunk (spanning bodies), then the total
  /// force m g + persistent + contact, with gravity g [m/s^2].
  void gather(BodyStore& bodies, const CandidateList& list, const PairPartition& partition,
              const Vec3& g, int threads, int parallel_threshold) const;

  /// True if the records hold the last force evaluation of the current pairs.
  bool valid() const { return m_hot_valid; }
  /// Geometry of candidate pair k at the last force evaluation (requires valid()).
  ContactGeometry pairGeometry(const CandidateList& list, size_t k, const BodyStore& bodies,
                               const bullet::CollisionAdapter& collision) const {
    const CandidatePair& p = list.pairs()[k];
    return geometryOf(m_hot[p.a], m_hot[p.b], p.a, bodies, collision);
  }
  /// Force on body b of pair k at the last evaluation, written while the pair touches [N].
  const Vec3& pairForce(size_t k) const { return m_pair_force[k]; }
  /// Touching pairs of the last evaluation [-].
  int activeContacts() const { return m_active_contacts; }
  /// Largest overlap over the smaller radius of the last evaluation [-].
  double maxOverlapFraction() const { return m_max_overlap_fraction; }

 private:
  /// Geometry of a pair of bodies a (A) and B at the last force evaluation: the pair loop's call.
  ContactGeometry geometryOf(const HotBody& A, const HotBody& B, BodyId a, const BodyStore& bodies,
                             const bullet::CollisionAdapter& collision) const;

  std::vector<HotBody, CacheAligned<HotBody>> m_hot;
  // Orientation of each non-sphere at the last force evaluation (a sphere's is not used).
  std::vector<Quat> m_hot_rot;
  // m_hot and m_hot_rot hold the last force evaluation of the current pairs (false after a
  // rebuild or a restore, until the next run). A pair's normal, overlap and point are not stored
  // by the pair loop (56 B of writes per touching pair and step, which only outputs read):
  // pairGeometry recomputes them from these, bitwise, when asked.
  bool m_hot_valid = false;
  std::vector<Vec3> m_pair_force;                      // on b [N], written while the pair touches
  std::vector<Vec3> m_pair_torque_a, m_pair_torque_b;  // about each body's centre [N m]
  int m_active_contacts = 0;
  double m_max_overlap_fraction = 0.0;
};

}  // namespace subgrade::world
