// The strike-off of the specimen's top under the plate: a pure filter of the imported spheres.
#include "scenarios/plate_load/strike_off.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace subgrade::scenarios {

double meanTopSurface(const std::vector<Sphere>& spheres, double box_size, double r_max) {
  // The same cells, clamping and sum order as measureLayer, so that both give the same value.
  const double L = box_size, cell = 2.0 * r_max;
  const int n = std::max(1, static_cast<int>(L / cell));
  std::vector<double> top(static_cast<size_t>(n * n), -std::numeric_limits<double>::infinity());
  for (const Sphere& s : spheres) {
    const int cx = std::clamp(static_cast<int>(s.center.x() / L * n), 0, n - 1);
    const int cy = std::clamp(static_cast<int>(s.center.y() / L * n), 0, n - 1);
    double& t = top[static_cast<size_t>(cx + n * cy)];
    t = std::max(t, s.center.z() + s.radius);
  }
  double sum = 0.0;
  int used = 0;
  for (const double t : top)
    if (std::isfinite(t)) {
      sum += t;
      ++used;
    }
  return used ? sum / used : 0.0;
}

StrikeOff strikeOff(const std::vector<Sphere>& spheres, double box_size, double r_max,
                    double footprint_radius, double strike_off) {
  StrikeOff out;
  out.footprint_radius = footprint_radius;
  out.surface = meanTopSurface(spheres, box_size, r_max);
  out.z_cut = out.surface - strike_off;
  if (!(strike_off > 0.0)) {
    out.kept = spheres;
    return out;
  }
  const double c = 0.5 * box_size;
  out.kept.reserve(spheres.size());
  for (const Sphere& s : spheres) {
    const double dx = s.center.x() - c, dy = s.center.y() - c;
    const bool under = std::sqrt(dx * dx + dy * dy) < footprint_radius;
    if (under && s.center.z() > out.z_cut)
      ++out.removed;
    else
      out.kept.push_back(s);
  }
  return out;
}

StrikeOff strikeOff(const std::vector<Sphere>& spheres, const PlateLoadConfig& cfg) {
  // A margin of one largest grain's diameter beyond the rim: no grain the plate's edge could
  // reach as it settles stands proud of the levelled spot.
  return strikeOff(spheres, cfg.box_size, cfg.r_max, 0.5 * cfg.plate_diameter + 2.0 * cfg.r_max,
                   cfg.strike_off);
}

}  // namespace subgrade::scenarios
