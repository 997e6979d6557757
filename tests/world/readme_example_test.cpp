// The README's example, compiled and run: a tile on a Zener support carries its own weight.
#include <gtest/gtest.h>

#include <stdexcept>

#include "world/burgers_support.hpp"
#include "world/dem_world.hpp"

using namespace subgrade;

TEST(ReadmeExample, TileOnAZenerSupportCarriesItsWeight) {
  // --- as in README.md ---
  world::WorldSettings ws;  // gravity, dt, skin, threads (SI units)
  ws.dt = 1e-5;
  world::DemWorld w(ws);
  world::BoxDef box;  // a tile, free to move vertically only
  box.position = {0, 0, -0.025};
  box.half_extents = {0.0125, 0.0125, 0.025};
  box.mass = 0.083;
  box.dofs = world::DofMask::verticalOnly();
  const BodyId tile = w.addBox(box);
  // Zener support (c1 < 0: Maxwell dashpot off): k1 [N/m], c1 [N s/m], k2 [N/m], c2 [N s/m].
  auto& support = w.emplaceCallback<world::BurgersSupport>(
      w, std::vector<BodyId>{tile}, rheology::BurgersParams{12500.0, -1.0, 6250.0, 12500.0},
      world::kVerticalAxis);  // reference = the current position
  for (int i = 0; i < 1000; ++i)
    if (auto r = w.step(); !r.ok()) throw std::runtime_error(r.message);
  Vec3 reaction = support.reaction(0);  // [N]; support.storeReference(w) re-stores the reference
  // --- end of the example ---
  // After 10 ms the tile rings on k1 (the stiff dashpot c2 locks the Kelvin-Voigt branch at this
  // time scale): the reaction is upward and below twice the weight (the overshoot bound of a load
  // applied suddenly); the tile has sunk by at least the reaction over k1 (the Maxwell spring's
  // share of the displacement).
  EXPECT_GT(reaction.z(), 0.0);
  EXPECT_LT(reaction.z(), 2.0 * 0.083 * 9.81);
  EXPECT_LT(w.position(tile).z(), -0.025 - reaction.z() / 12500.0 * 0.99);
  EXPECT_EQ(reaction.x(), 0.0);
}
