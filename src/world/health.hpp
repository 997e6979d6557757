#pragma once
/// The health checks after each step: non-finite state, excessive overlap, and (every few steps)
/// the time step against the critical one estimated from the touching contacts and the callbacks.
#include <memory>
#include <vector>

#include "core/types.hpp"
#include "world/body_store.hpp"
#include "world/candidate_list.hpp"
#include "world/contact_model.hpp"
#include "world/pair_loop.hpp"

namespace subgrade::world {

namespace bullet {
class CollisionAdapter;
}
class PreIntegrationCallback;
struct StepReport;
struct WorldSettings;

/// What the health check reads of the world.
struct HealthInputs {
  const BodyStore& bodies;
  const CandidateList& list;
  const ContactModelTable& models;
  const PairLoop& pair_loop;
  const bullet::CollisionAdapter* collision;  ///< null before the first step
  const std::vector<std::unique_ptr<PreIntegrationCallback>>& callbacks;
  const WorldSettings& settings;
  bool nonfinite;     ///< the integration found a non-finite state
  double time;        ///< of the current positions [s]
  double force_time;  ///< of the last force evaluation [s]
  long steps;         ///< steps done [-]
};

class HealthCheck {
 public:
  /// The report of the step just done: the first problem found, else Ok.
  StepReport check(const HealthInputs& in) const;
  /// Gershgorin estimate of the critical time step of the last force evaluation [s] (kInf if
  /// nothing couples); worst: the body of the largest bound, kNoBody if none. No allocation once
  /// the scratch is sized.
  double estimateCriticalTimeStep(const HealthInputs& in, BodyId& worst) const;

 private:
  /// Adds the rotation rows of bodies on a rotational support to lambda_rot [1/s^2].
  void addRotationalSupportRows(const HealthInputs& in, std::vector<double>& lambda_rot) const;
  mutable std::vector<double> m_k_body, m_lambda;  // per body: callback stiffness, eigenvalue bound
  mutable std::vector<double> m_lambda_rot;        // per sphere: the bound of its rotation rows
  mutable std::vector<std::uint8_t> m_rot_supported;  // per body: 1 if on a rotational support
};

}  // namespace subgrade::world
