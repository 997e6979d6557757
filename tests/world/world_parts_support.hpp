#pragma once
// What the tests of the world's parts share: bodies pushed into a BodyStore by hand and a linear
// contact model, without a world.
#include "core/types.hpp"
#include "world/body_store.hpp"
#include "world/contact_model.hpp"

namespace subgrade::world::test {

inline constexpr double kSkin = 1e-3;  // [m]

/// A sphere of radius 0.01 m and mass 1 kg at x.
inline BodyId addSphere(BodyStore& b, const Vec3& x, MaterialId mat = 0) {
  const BodyId id = b.push(ShapeKind::Sphere, x, Quat::Identity(), mat, DofMask::free());
  b.mass[id] = 1.0;
  b.inv_mass[id] = 1.0;
  b.radius[id] = 0.01;
  return id;
}

inline ContactModelTable linearModels() {
  ContactModelTable t;
  t.set(0, 0, ContactModel::makeLinear({}));
  return t;
}

}  // namespace subgrade::world::test
