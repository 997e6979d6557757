#include "scenarios/materials.hpp"

namespace subgrade::scenarios {

rheology::HertzMaterial hertzMaterial(const MaterialConfig& m) {
  return {m.young, m.poisson, m.friction, m.rolling_friction};
}

void setGranularContactModels(world::DemWorld& w, const MaterialConfig& particles,
                              const MaterialConfig& tiles, const MaterialConfig& plate,
                              const MaterialConfig& walls, double restitution,
                              const rheology::RollingParams& rolling, bool yade_face_radius) {
  const auto p = hertzMaterial(particles);
  // face: R* = factor R for a sphere on that material's faces (tiles and walls are boxes, the
  // plate is facets); Yade's refR convention when asked, else the true Hertz value.
  auto model = [&](const MaterialConfig& other, const rheology::RollingParams& r, double face) {
    rheology::HertzMindlinPair pair =
        rheology::makeHertzMindlinPair(p, hertzMaterial(other), restitution, r);
    pair.face_radius_factor = yade_face_radius ? face : 1.0;
    return world::ContactModel::makeHertz(pair);
  };
  rheology::RollingParams wall_rolling = rolling;
  if (walls.friction == 0.0) wall_rolling.model = rheology::RollingModel::None;
  w.setContactModel(kParticles, kParticles, model(particles, rolling, 1.0));
  w.setContactModel(kParticles, kTiles, model(tiles, rolling, 0.5));
  w.setContactModel(kParticles, kPlate, model(plate, rolling, 2.0 / 3.0));
  w.setContactModel(kParticles, kWalls, model(walls, wall_rolling, 0.5));
}

void setPlateLoadContactModels(world::DemWorld& w, const PlateLoadConfig& c, GranularPhase phase) {
  if (phase == GranularPhase::Material) {
    setGranularContactModels(w, c.particles, c.tiles, c.plate_material, c.walls, c.restitution,
                             rollingParams(c), c.face_radius == FaceRadius::Yade);
    return;
  }
  // Deposition: the same elastic constants, the preparation's friction and (epsd2) rolling
  // resistance. The contact histories carry over at the switch; after a frictionless deposition
  // they are zero (the cap mu Fn = 0 holds every spring at zero), so the materials' friction acts
  // on the increments from t_plate on.
  auto deposit = [&](MaterialConfig m) {
    m.friction = c.deposition_friction;
    m.rolling_friction = c.deposition_rolling_friction;
    return m;
  };
  rheology::RollingParams r;
  r.model = rheology::RollingModel::Epsd2;
  setGranularContactModels(w, deposit(c.particles), deposit(c.tiles), deposit(c.plate_material),
                           c.walls, c.restitution, r, c.face_radius == FaceRadius::Yade);
}

std::vector<BodyId> addSquareFunnel(world::DemWorld& w, double L, double z_bottom, double z_top,
                                    double thickness) {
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
