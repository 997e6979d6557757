#pragma once
/// The viscoelastic boundary condition of the paper (§2.1): each constrained body gets the reaction
/// of a Burgers element driven by its displacement from a stored reference position. A client of
/// the world's pre-integration callback API. The same support also carries a generalized Kelvin
/// chain (rheology/kelvin_chain.hpp) per constrained axis instead, built from KelvinChainParams.
#include <array>
#include <optional>
#include <vector>

#include "core/types.hpp"
#include "rheology/burgers.hpp"
#include "rheology/kelvin_chain.hpp"
#include "world/dem_world.hpp"

namespace subgrade::world {

/// Which world axes a support constrains (tiles: z only).
using AxisMask = std::array<bool, 3>;
inline constexpr AxisMask kAllAxes{true, true, true};
inline constexpr AxisMask kVerticalAxis{false, false, true};

class BurgersSupport final : public PreIntegrationCallback {
 public:
  /// Attaches one element per constrained axis of each body and stores the current positions as
  /// the reference. Throws InputError on invalid parameters or body ids.
  BurgersSupport(const DemWorld& world, std::vector<BodyId> bodies,
                 const rheology::BurgersParams& params, AxisMask axes = kAllAxes);
  /// The same with a Kelvin chain per constrained axis (KelvinChainStepper). Throws InputError on
  /// invalid parameters or body ids.
  BurgersSupport(const DemWorld& world, std::vector<BodyId> bodies,
                 const rheology::KelvinChainParams& chain, AxisMask axes = kAllAxes);

  /// Re-stores the current positions as the reference; every element starts relaxed there.
  void storeReference(const DemWorld& world);

  void apply(DemWorld& world) override;
  void addStiffness(std::vector<double>& per_body) const override;

  int size() const { return static_cast<int>(m_bodies.size()); }
  BodyId body(int k) const { return m_bodies[k]; }
  /// Reaction on body k at the last step (world frame) [N].
  const Vec3& reaction(int k) const { return m_reaction[k]; }
  /// Displacement of body k from its reference at the last step [m].
  const Vec3& displacement(int k) const { return m_disp[k]; }
  const Vec3& reference(int k) const { return m_ref[k]; }
  /// Sum of all reactions at the last step [N].
  Vec3 totalReaction() const;
  /// The Burgers parameters (unused when isKelvinChain()) [N/m, N s/m].
  const rheology::BurgersParams& params() const { return m_params; }
  /// Whether the elements are Kelvin chains (the chain constructor).
  bool isKelvinChain() const { return m_chain.has_value(); }
  /// The chain's parameters; isKelvinChain() only [N/m, N s/m].
  const rheology::KelvinChainParams& chainParams() const { return m_chain->params(); }

  /// Internal state, for checkpoints: per body, per axis.
  const std::vector<std::array<rheology::BurgersState, 3>>& states() const { return m_state; }
  void restore(std::vector<Vec3> reference,
               std::vector<std::array<rheology::BurgersState, 3>> states);
  /// Kelvin chains, for checkpoints: per body, per constrained axis: s, z_1..z_N, u_prev [m].
  std::vector<double> chainStateArray() const;
  /// Restores what chainStateArray() gave (after restore() set the references); false (nothing
  /// changed) if its size does not match.
  bool restoreChainState(const std::vector<double>& flat);

 private:
  std::vector<BodyId> m_bodies;
  rheology::BurgersParams m_params;
  AxisMask m_axes;
  rheology::BurgersStepper m_stepper;
  std::vector<Vec3> m_ref, m_reaction, m_disp;
  std::vector<std::array<rheology::BurgersState, 3>> m_state;
  // The Kelvin-chain form (then m_state stays zero and unused).
  std::optional<rheology::KelvinChainStepper> m_chain;
  std::vector<std::array<rheology::KelvinChainState, 3>> m_chain_state;
  int constrainedAxes() const;
  void applyChain(DemWorld& world);
};

}  // namespace subgrade::world
