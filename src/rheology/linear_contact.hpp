#pragma once
/// Linear spring-dashpot contact with Coulomb friction and an incremental tangential spring
/// (the law of the soft-contact validation, paper §2.2.2). Pure function, no Bullet.
#include <string>
#include <vector>

#include "rheology/contact_types.hpp"

namespace subgrade::rheology {

struct LinearContactParams {
  double kn = 1.0e4;  ///< normal stiffness [N/m] (k3 of the paper)
  double cn = 0.0;    ///< normal viscous damping [N s/m]; 0: none
  double kt = 0.0;    ///< tangential stiffness [N/m]; 0: no tangential force
  double mu = 0.0;    ///< Coulomb friction coefficient [-]
};

/// Every problem, naming the field, its value and the allowed range.
std::vector<std::string> validate(const LinearContactParams& p);

/// Fn = kn delta - cn vn (never tensile); Ft incremental spring capped at mu Fn.
ContactLoad linearContact(const LinearContactParams& p, const ContactKinematics& k,
                          ContactHistory& h);

}  // namespace subgrade::rheology
