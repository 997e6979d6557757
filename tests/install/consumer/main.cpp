// A tile on a Zener support (Maxwell spring k1 in series with Kelvin-Voigt k2 || c2) under its
// own weight comes to rest where the support carries the weight, m g, at a settlement of
// m g (1/k1 + 1/k2): the closed form this program checks (exit 1 when off). It also finds the
// installed plate mesh through findDataFile.
#include <cmath>
#include <cstdio>

#include "core/data_files.hpp"
#include "world/burgers_support.hpp"
#include "world/dem_world.hpp"

using namespace subgrade;

int main() {
  const double m = 0.083, g = 9.81, k1 = 12500.0, k2 = 6250.0, c2 = 50.0;  // kg, m/s^2, N/m, N s/m
  world::WorldSettings ws;
  ws.dt = 1e-5;  // [s]
  world::DemWorld w(ws);
  world::BoxDef box;
  box.position = {0, 0, 0};
  box.half_extents = {0.0125, 0.0125, 0.025};
  box.mass = m;
  box.dofs = world::DofMask::verticalOnly();
  const BodyId tile = w.addBox(box);
  auto& support = w.emplaceCallback<world::BurgersSupport>(
      w, std::vector<BodyId>{tile}, rheology::BurgersParams{k1, -1.0, k2, c2},
      world::kVerticalAxis);
  for (int i = 0; i < 30000; ++i)  // 0.3 s: the slowest mode decays at 106 /s
    if (auto r = w.step(); !r.ok()) {
      std::fprintf(stderr, "consumer: %s\n", r.message.c_str());
      return 1;
    }
  const double force = support.reaction(0).z();     // [N]
  const double settlement = -w.position(tile).z();  // [m]
  const double want_u = m * g * (1.0 / k1 + 1.0 / k2);
  std::printf("support force %.9g N (m g = %.9g N), settlement %.9g m (closed form %.9g m)\n",
              force, m * g, settlement, want_u);
  std::printf("plate mesh %s\n", findDataFile("assets/plate.obj", "plate mesh").c_str());
  const bool ok =
      std::abs(force - m * g) < 1e-6 * m * g && std::abs(settlement - want_u) < 1e-6 * want_u;
  return ok ? 0 : 1;
}
