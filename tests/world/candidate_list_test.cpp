// Tests of the candidate list without a world: orientation, order, filter, history merge,
// incidence.
#include "world/candidate_list.hpp"

#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include "world/body_store.hpp"
#include "world/contact_model.hpp"
#include "world_parts_support.hpp"

using namespace subgrade;
using namespace subgrade::world;
using namespace subgrade::world::test;

namespace {

std::vector<std::pair<BodyId, BodyId>> pairsOf(const CandidateList& list) {
  std::vector<std::pair<BodyId, BodyId>> out;
  for (const CandidatePair& p : list.pairs()) out.emplace_back(p.a, p.b);
  return out;
}

}  // namespace

TEST(CandidateList, SortsOrientsAndDropsPairsBeyondTheSkin) {
  BodyStore b;
  addSphere(b, Vec3(0, 0, 0));       // 0
  addSphere(b, Vec3(0.0205, 0, 0));  // 1: 0.5 mm gap to 0
  addSphere(b, Vec3(0.05, 0, 0));    // 2: far from both
  const BodyId box =
      b.push(ShapeKind::Box, Vec3(0, 0, -1), Quat::Identity(), 0, DofMask::fixed());  // 3
  const ContactModelTable models = linearModels();
  CandidateList list;
  list.broadphasePairs() = {{1, 0}, {2, 0}, {0, box}, {1, 2}};
  list.rebuild(b, models, kSkin, 1, 4096);
  // The box is always body a; sphere pairs are kept within one skin; sorted by (a, b).
  const std::vector<std::pair<BodyId, BodyId>> expected{{1, 0}, {box, 0}};
  EXPECT_EQ(pairsOf(list), expected);
}

TEST(CandidateList, CarriesHistoriesAndTouchFlagsOfPairsThatStay) {
  BodyStore b;
  for (int i = 0; i < 4; ++i) addSphere(b, Vec3(0.0201 * i, 0, 0));
  const ContactModelTable models = linearModels();
  CandidateList list;
  list.broadphasePairs() = {{0, 1}, {1, 2}};
  list.rebuild(b, models, kSkin, 1, 4096);
  ASSERT_EQ(list.size(), 2u);
  list.pairs()[1].history.tangential_force = Vec3(1, 2, 3);  // pair (1, 2)
  list.touch()[1] = 1;
  // The next rebuild loses (0, 1), keeps (1, 2) and gains (2, 3), given in another order.
  list.broadphasePairs() = {{2, 3}, {1, 2}};
  list.rebuild(b, models, kSkin, 1, 4096);
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list.pairs()[0].a, 1);
  EXPECT_EQ(list.pairs()[0].b, 2);
  EXPECT_EQ(list.pairs()[0].history.tangential_force, Vec3(1, 2, 3));
  EXPECT_EQ(list.touch()[0], 1);
  EXPECT_EQ(list.pairs()[1].history.tangential_force, Vec3::Zero());
  EXPECT_EQ(list.touch()[1], 0);
}

TEST(CandidateList, IncidenceListsEachBodysPairsInPairOrder) {
  BodyStore b;
  for (int i = 0; i < 4; ++i) addSphere(b, Vec3(0.0201 * (i % 2), 0.0201 * (i / 2), 0));
  const ContactModelTable models = linearModels();
  CandidateList list;
  // (1, 2) is a diagonal, beyond the skin.
  list.broadphasePairs() = {{2, 3}, {0, 2}, {1, 2}, {1, 3}, {0, 1}};
  list.rebuild(b, models, kSkin, 1, 4096);
  ASSERT_EQ(list.size(), 4u);
  for (BodyId i = 0; i < 4; ++i) {
    int last = -1;
    for (int e = list.incStart()[i]; e < list.incStart()[i + 1]; ++e) {
      const int k = list.incPair()[e];
      EXPECT_GT(k, last);
      last = k;
      const CandidatePair& p = list.pairs()[k];
      EXPECT_EQ(list.incIsB()[e] ? p.b : p.a, i);
    }
  }
  EXPECT_EQ(list.incStart()[4], 8);
}
