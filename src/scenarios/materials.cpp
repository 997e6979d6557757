#include "scenarios/materials.hpp"

namespace subgrade::scenarios {

rheology::HertzMaterial hertzMaterial(const MaterialConfig& m) {
  return {m.young, m.poisson, m.friction, m.rolling_friction};
}

void setGranularContactModels(world::DemWorld& w, const MaterialConfig& particles, const MaterialConfig& tiles,
                              const MaterialConfig& plate, const MaterialConfig& walls, double restitution) {
  const auto p = hertzMaterial(particles);
  auto model = [&](const MaterialConfig& other) {
    return world::ContactModel::makeHertz(rheology::makeHertzMindlinPair(p, hertzMaterial(other), restitution));
  };
  w.setContactModel(kParticles, kParticles, model(particles));
  w.setContactModel(kParticles, kTiles, model(tiles));
  w.setContactModel(kParticles, kPlate, model(plate));
  w.setContactModel(kParticles, kWalls, model(walls));
}

std::vector<BodyId> addSquareFunnel(world::DemWorld& w, double L, double z_bottom, double z_top, double thickness) {
  const double h = 0.5 * (z_top - z_bottom), zc = 0.5 * (z_top + z_bottom), t = 0.5 * thickness;
  std::vector<BodyId> ids;
  auto wall = [&](const Vec3& c, const Vec3& half) {
    world::BoxDef b;
    b.position = c;
    b.half_extents = half;
    b.material = kWalls;
    b.dofs = world::DofMask::fixed();
    ids.push_back(w.addBox(b));
  };
  // x walls span the full outer width so the corners are closed.
  wall(Vec3(-t, 0.5 * L, zc), Vec3(t, 0.5 * L + thickness, h));
  wall(Vec3(L + t, 0.5 * L, zc), Vec3(t, 0.5 * L + thickness, h));
  wall(Vec3(0.5 * L, -t, zc), Vec3(0.5 * L, t, h));
  wall(Vec3(0.5 * L, L + t, zc), Vec3(0.5 * L, t, h));
  return ids;
}

}  // namespace subgrade::scenarios
