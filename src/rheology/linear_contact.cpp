#include "rheology/linear_contact.hpp"

#include <cmath>

#include "core/error.hpp"

namespace subgrade::rheology {

std::vector<std::string> validate(const LinearContactParams& p) {
  std::vector<std::string> out;
  auto nonneg = [&](const char* name, double v, bool positive) {
    if (!std::isfinite(v) || v < 0.0 || (positive && v == 0.0))
      out.push_back(std::string(name) + " = " + formatValue(v) + " is invalid: allowed " +
                    (positive ? "finite > 0" : "finite >= 0"));
  };
  nonneg("kn [N/m]", p.kn, true);
  nonneg("cn [N s/m]", p.cn, false);
  nonneg("kt [N/m]", p.kt, false);
  nonneg("mu [-]", p.mu, false);
  return out;
}

ContactLoad linearContact(const LinearContactParams& p, const ContactKinematics& k,
                          ContactHistory& h) {
  ContactLoad load;
  if (k.overlap <= 0.0) return load;
  const Vec3& n = k.normal;
  const double vn = k.rel_velocity.dot(n);  // > 0: separating
  // Normal force on b: repulsive spring, damping opposes the approach; never tensile.
  const double fn = std::max(0.0, p.kn * k.overlap - p.cn * vn);
  load.normal_force = fn;
  load.force = fn * n;
  if (p.kt > 0.0) {
    Vec3 ft = rotateIntoTangentPlane(h.tangential_force, n);
    const Vec3 vt = k.rel_velocity - vn * n;
    ft -= p.kt * vt * k.dt;  // elastic increment opposing the tangential slip of b
    const double cap = p.mu * fn;
    const double mag = ft.norm();
    if (mag > cap) ft *= (mag > 0.0 ? cap / mag : 0.0);
    h.tangential_force = ft;
    load.force += ft;
  }
  return load;
}

}  // namespace subgrade::rheology
