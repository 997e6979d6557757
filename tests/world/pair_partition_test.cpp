// Tests of the pair partition without a world: cuts by measured cost, owner chunks, spanning
// bodies.
#include "world/pair_partition.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "world/body_store.hpp"
#include "world/candidate_list.hpp"
#include "world/contact_model.hpp"
#include "world_parts_support.hpp"

using namespace subgrade;
using namespace subgrade::world;
using namespace subgrade::world::test;

TEST(PairPartition, CutsEquallyFirstThenByMeasuredCost) {
  PairPartition part;
  part.cut(100, 2, 1);
  ASSERT_EQ(part.chunkCount(), 2);
  EXPECT_EQ(part.chunkBegin(1), 50);
  // The first chunk took three times the second: the next cut shares the cost equally, at 2/3 of
  // the first chunk.
  part.addChunkSeconds(0, 3.0);
  part.addChunkSeconds(1, 1.0);
  part.cut(100, 2, 1);
  EXPECT_EQ(part.chunkBegin(1), 33);
  EXPECT_EQ(part.chunkBegin(2), 100);
  // Serial: one chunk.
  part.cut(100, 1, 1);
  EXPECT_EQ(part.chunkCount(), 1);
}

TEST(PairPartition, OwnerIsTheChunkOfTheFirstPairAndSpanningBodiesAreListed) {
  BodyStore b;
  for (int i = 0; i < 4; ++i) addSphere(b, Vec3(0.0201 * i, 0, 0));
  addSphere(b, Vec3(1, 1, 1));  // 4: no pairs
  const ContactModelTable models = linearModels();
  CandidateList list;
  list.broadphasePairs() = {{0, 1}, {1, 2}, {2, 3}};
  list.rebuild(b, models, kSkin, 1, 4096);
  ASSERT_EQ(list.size(), 3u);
  PairPartition part;
  part.cut(3, 2, 1);  // chunks [0, 1), [1, 3)
  part.assignBodies(list, b.size());
  EXPECT_EQ(part.chunkOf(0), 0);
  EXPECT_EQ(part.chunkOf(1), 0);  // pairs 0 and 1: spans
  EXPECT_EQ(part.chunkOf(2), 1);
  EXPECT_EQ(part.chunkOf(3), 1);
  EXPECT_EQ(part.chunkOf(4), PairPartition::kNoChunk);
  ASSERT_EQ(part.spanning(), std::vector<int>{1});
  EXPECT_EQ(list.incPair()[part.spanFrom()[0]], 1);  // its first pair beyond chunk 0
}
