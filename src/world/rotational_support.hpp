#pragma once
/// A Burgers law on the rotation of constrained bodies (beyond the paper, whose supports constrain
/// translations only): each body gets the reaction moment of one Burgers element per chosen world
/// axis, driven by the small-angle rotation vector from its stored reference orientation. A
/// client of the world's pre-integration callback API, like BurgersSupport.
#include <array>
#include <optional>
#include <vector>

#include "core/types.hpp"
#include "rheology/burgers.hpp"
#include "world/burgers_support.hpp"
#include "world/dem_world.hpp"

namespace subgrade::world {

/// Tilt about the horizontal axes x and y (tiles on a rotational foundation).
inline constexpr AxisMask kTiltAxes{true, true, false};

class RotationalBurgersSupport final : public PreIntegrationCallback {
 public:
  /// One parameter set per world axis (k1, k2 in [N m/rad], c1, c2 in [N m s/rad]; the sets of
  /// axes that are not constrained are not read). Stores the current orientations as the
  /// reference. Throws InputError on invalid parameters (of a constrained axis) or body ids.
  RotationalBurgersSupport(const DemWorld& world, std::vector<BodyId> bodies,
                           const std::array<rheology::BurgersParams, 3>& params,
                           AxisMask axes = kTiltAxes);

  /// Re-stores the current orientations as the reference; every element starts relaxed there.
  void storeReference(const DemWorld& world);

  void apply(DemWorld& world) override;
  /// The largest one-step stiffness dM/dtheta over the constrained axes (for the critical time
  /// step) [N m/rad].
  double rotationalStiffness() const;

  int size() const { return static_cast<int>(m_bodies.size()); }
  BodyId body(int k) const { return m_bodies[k]; }
  /// Reaction moment on body k at the last step (world frame) [N m].
  const Vec3& moment(int k) const { return m_moment[k]; }
  /// Rotation vector of body k from its reference at the last step (world frame) [rad].
  const Vec3& rotation(int k) const { return m_rotation[k]; }
  const Quat& reference(int k) const { return m_ref[k]; }
  const std::array<rheology::BurgersParams, 3>& params() const { return m_params; }
  const AxisMask& axes() const { return m_axes; }

  /// Internal state, for checkpoints: per body, per axis.
  const std::vector<std::array<rheology::BurgersState, 3>>& states() const { return m_state; }
  void restore(std::vector<Quat> reference,
               std::vector<std::array<rheology::BurgersState, 3>> states);

  /// The rotation vector angle * axis of q relative to q_ref, q = exp(theta) q_ref, world frame,
  /// angle in [0, pi] [rad].
  static Vec3 rotationVector(const Quat& q, const Quat& q_ref);

 private:
  std::vector<BodyId> m_bodies;
  std::array<rheology::BurgersParams, 3> m_params;
  AxisMask m_axes;
  std::array<std::optional<rheology::BurgersStepper>, 3> m_stepper;
  std::vector<Quat> m_ref;
  std::vector<Vec3> m_moment, m_rotation;
  std::vector<std::array<rheology::BurgersState, 3>> m_state;
};

}  // namespace subgrade::world
