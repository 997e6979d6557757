#include "world/pair_loop.hpp"

#include <omp.h>

#include <algorithm>
#include <array>

#include "core/parallel.hpp"
#include "rheology/hertz_mindlin.hpp"
#include "rheology/linear_contact.hpp"
#include "world/bullet/collision_adapter.hpp"

namespace subgrade::world {

using rheology::ContactHistory;
using rheology::ContactKinematics;
using rheology::ContactLoad;

void PairLoop::resize(size_t np) {
  m_pair_force.resize(np);
  m_pair_torque_a.resize(np);
  m_pair_torque_b.resize(np);
  m_hot_valid = false;  // until the pair loop has evaluated the new list
}

void PairLoop::run(BodyStore& bodies, CandidateList& list, PairPartition& partition,
                   const ContactModelTable& models, const bullet::CollisionAdapter& collision,
                   double dt, int threads, int parallel_threshold) {
  const int nm = models.materialCount();
  const ContactModel* const model_table = models.data();
  CandidateList::Pairs& pairs = list.pairs();
  std::vector<std::uint8_t>& touch = list.touch();
  // Per pair: geometry at the current positions, then (if it touches) kinematics, the contact law
  // and the loads, in blocks of candidates (see run_chunk). A pair that does not touch costs its
  // geometry test only (its history is reset once, when it separates; its loads are not read by
  // the gather).
  struct Acc {
    double max_frac;
    int active;
  };
  // What a pair reads of its two bodies, packed per body (one pass over the bodies): the pair
  // loop then touches two records instead of a dozen arrays at random places. The values are the
  // same expressions as DemWorld::velocity() and the predicted angular velocity: bitwise the same
  // loads.
  const int n_bodies = bodies.size();
  m_hot.resize(static_cast<size_t>(n_bodies));
  m_hot_rot.resize(static_cast<size_t>(n_bodies));
  // A body without candidate pairs (most of a loose bed while it falls) is read by no pair: its
  // record is not written (outputs read the records of pairs only).
  parallelFor(n_bodies, threads, parallel_threshold, [&](int i) {
    if (partition.chunkOf(i) == PairPartition::kNoChunk) return;
    HotBody& h = m_hot[i];
    h.pos = bodies.pos[i];
    h.radius = bodies.radius[i];
    h.vel = bodies.vel_half[i] + 0.5 * dt * bodies.acc[i];
    h.mass = bodies.inv_mass[i] > 0.0 ? bodies.mass[i] : kInf;
    h.angvel = bodies.angvel_half[i] + 0.5 * dt * bodies.angacc[i];
    h.material = bodies.material[i];
    h.kind = bodies.kind[i];
    if (h.kind != ShapeKind::Sphere) m_hot_rot[i] = bodies.rot[i];
    // Bodies owned by a chunk sum into these in the pair loop; the others get theirs in the gather.
    bodies.contact_force[i].setZero();
    bodies.contact_torque[i].setZero();
  });
  // The geometry of candidate k: false if it does not touch (its history is reset once, when
  // it separates).
  auto geometry = [&](int k, ContactGeometry& g) {
    CandidatePair& pair = pairs[k];
    const HotBody& A = m_hot[pair.a];
    const HotBody& B = m_hot[pair.b];
    // Sphere pairs (body a is a sphere only if b is one) take the inline test directly.
    g = A.kind == ShapeKind::Sphere ? sphereSphere(A.pos, A.radius, B.pos, B.radius)
                                    : geometryOf(A, B, pair.a, bodies, collision);
    if (!g.touching) {
      if (touch[k]) {
        pair.history = ContactHistory{};
        touch[k] = 0;
      }
      return false;
    }
    touch[k] = 1;
    return true;
  };
  // The law and the loads of a touching candidate k with geometry g.
  auto evaluate = [&](int k, const ContactGeometry& g, int c) {
    CandidatePair& pair = pairs[k];
    const HotBody& A = m_hot[pair.a];
    const HotBody& B = m_hot[pair.b];
    const BodyId a = pair.a;
    ContactKinematics kin;
    kin.normal = g.normal;
    kin.overlap = g.overlap;
    kin.dt = dt;
    kin.rel_velocity =
        (B.vel + B.angvel.cross(g.point - B.pos)) - (A.vel + A.angvel.cross(g.point - A.pos));
    kin.rel_angular_velocity = B.angvel - A.angvel;
    const bool sphere_a = A.kind == ShapeKind::Sphere;
    const ContactModel& model = model_table[A.material * nm + B.material];
    ContactLoad load;
    switch (model.kind) {
      case ContactModel::Kind::Linear:
        load = rheology::linearContact(model.linear, kin, pair.history);
        break;
      case ContactModel::Kind::HertzMindlin: {
        const double ra = sphere_a ? A.radius : kInf;
        const double Rs = sphere_a ? rheology::effectiveRadius(ra, B.radius)
                                   : model.hertz.face_radius_factor * B.radius;
        load = rheology::hertzMindlin(model.hertz, Rs, rheology::meanRadius(ra, B.radius),
                                      rheology::effectiveMass(A.mass, B.mass), kin, pair.history);
        break;
      }
      case ContactModel::Kind::None:
        break;
    }
    m_pair_force[k] = load.force;
    // The loads go straight onto each body whose first pair lies in this chunk; a body whose
    // pairs go on into later chunks gets theirs from the gather, which reads their torques.
    const Vec3 torque_b = (g.point - B.pos).cross(load.force) + load.moment;
    const Vec3 torque_a = (g.point - A.pos).cross(-load.force) - load.moment;
    const BodyId b = pair.b;
    if (partition.chunkOf(b) == c) {
      bodies.contact_force[b] += load.force;
      bodies.contact_torque[b] += torque_b;
    } else {
      m_pair_torque_b[k] = torque_b;
    }
    if (partition.chunkOf(a) == c) {
      bodies.contact_force[a] -= load.force;
      bodies.contact_torque[a] += torque_a;
    } else {
      m_pair_torque_a[k] = torque_a;
    }
    const double rmin = sphere_a ? std::min(A.radius, B.radius) : B.radius;
    return Acc{g.overlap / rmin, 1};
  };
  const auto combine = [](Acc x, Acc y) {
    return Acc{std::max(x.max_frac, y.max_frac), x.active + y.active};
  };
  // The pair range is cut into the partition's contiguous chunks, one task each (one chunk when
  // serial). A pair's loads go straight onto each of its bodies whose first pair lies in this
  // chunk (chunkOf, set at the rebuild), in ascending pair order: the order of the body's
  // incidence list (sorted by pair), so the sums are bitwise those of one thread. For the few
  // bodies whose pairs go on into later chunks, the gather adds the rest afterwards, in order.
  const int chunks = partition.chunkCount();
  constexpr int kPrefetch = 8;
  // Blocks of candidates: the geometry of the whole block first (short independent tests, about
  // half of which fail on a loose bed), then the law for the touching ones in pair order. The
  // branch on touching no longer sits between two laws, and the tests of a block overlap in the
  // pipeline. The same values in the same order as one pass: bitwise the same loads and sums.
  constexpr int kBlock = 32;
  auto run_chunk = [&](int c) {
    const double t0 = omp_get_wtime();
    Acc local{0.0, 0};
    const int end = partition.chunkBegin(c + 1);
    std::array<int, kBlock> touching;
    std::array<ContactGeometry, kBlock> geo;
    for (int k0 = partition.chunkBegin(c); k0 < end; k0 += kBlock) {
      const int k1 = std::min(end, k0 + kBlock);
      int nt = 0;
      for (int k = k0; k < k1; ++k) {
        // Body b of a pair is a neighbour of a a few layers of ids away: a read the hardware
        // cannot predict. Fetch the record of the pair kPrefetch ahead (both cache lines of it).
        if (k + kPrefetch < end) {
          const char* next = reinterpret_cast<const char*>(&m_hot[pairs[k + kPrefetch].b]);
          __builtin_prefetch(next);
          __builtin_prefetch(next + sizeof(HotBody) - 1);
        }
        if (geometry(k, geo[nt])) touching[nt++] = k;
      }
      for (int t = 0; t < nt; ++t) local = combine(local, evaluate(touching[t], geo[t], c));
    }
    if (chunks > 1) partition.addChunkSeconds(c, omp_get_wtime() - t0);
    return local;
  };
  Acc acc{0.0, 0};
  if (chunks <= 1) {
    if (chunks == 1) acc = run_chunk(0);
  } else {
    std::array<Acc, kMaxThreads> partial;
    partial.fill(Acc{0.0, 0});
#pragma omp parallel for num_threads(threads) schedule(static, 1)
    for (int c = 0; c < chunks; ++c) partial[c] = run_chunk(c);
    for (int c = 0; c < chunks; ++c) acc = combine(acc, partial[c]);
  }
  m_active_contacts = acc.active;
  m_max_overlap_fraction = acc.max_frac;
  m_hot_valid = true;
}

ContactGeometry PairLoop::geometryOf(const HotBody& A, const HotBody& B, BodyId a,
                                     const BodyStore& bodies,
                                     const bullet::CollisionAdapter& collision) const {
  switch (A.kind) {
    case ShapeKind::Sphere:
      return sphereSphere(A.pos, A.radius, B.pos, B.radius);
    case ShapeKind::Box:
      return boxSphere(A.pos, m_hot_rot[a], bodies.half[a], B.pos, B.radius);
    case ShapeKind::Mesh:
      return collision.meshContact(a, A.pos, m_hot_rot[a], B.pos, B.radius);
  }
  return {};
}

void PairLoop::gather(BodyStore& bodies, const CandidateList& list, const PairPartition& partition,
                      const Vec3& g, int threads, int parallel_threshold) const {
  const int n = bodies.size();
  const std::vector<int>& spanning = partition.spanning();
  const std::vector<int>& span_from = partition.spanFrom();
  const std::vector<int>& inc_start = list.incStart();
  const std::vector<int>& inc = list.incPair();
  const std::vector<std::uint8_t>& inc_is_b = list.incIsB();
  const std::vector<std::uint8_t>& touch = list.touch();
  // Bodies whose pairs lie in several chunks of the pair loop add here, in pair order, the pairs
  // beyond their first chunk to what that chunk summed. They cluster (the walls and the spheres
  // along them, near a chunk boundary), so they are split evenly over the threads first; then
  // every body adds gravity and its persistent force.
  const auto sum_spanning = [&](int s) {
    const int i = spanning[s];
    Vec3 f = bodies.contact_force[i], t = bodies.contact_torque[i];
    for (int e = span_from[s]; e < inc_start[i + 1]; ++e) {
      const int k = inc[e];
      if (!touch[k]) continue;
      if (inc_is_b[e]) {
        f += m_pair_force[k];
        t += m_pair_torque_b[k];
      } else {
        f -= m_pair_force[k];
        t += m_pair_torque_a[k];
      }
    }
    bodies.contact_force[i] = f;
    bodies.contact_torque[i] = t;
  };
  const auto total = [&](int i) {
    bodies.force[i] = (bodies.mass[i] * g + bodies.persistent_force[i]) + bodies.contact_force[i];
  };
  parallelForThen(static_cast<int>(spanning.size()), n, threads, parallel_threshold, sum_spanning,
                  total);
}

}  // namespace subgrade::world
