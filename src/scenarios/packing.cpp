#include "scenarios/packing.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <random>
#include <string_view>
#include <unordered_map>

#include "core/error.hpp"

namespace subgrade::scenarios {

namespace {

// Relative slack between the lattice and the region walls: the cells are counted as if the
// spacing were larger by this fraction, so the outermost spheres keep a margin of about
// 1e-12 * extent to the wall, far above the rounding of the centre arithmetic (~1e-16 relative)
// and far below anything physical.
constexpr double kSlack = 1e-12;

// Largest packing generated in one go (memory ~ 40 B per sphere: 4 GB at this size).
constexpr std::int64_t kMaxSpheres = 100'000'000;

// Uniform double in [0, 1) from the top 53 bits of one raw draw. std::mt19937_64's output
// sequence is fixed by the standard; std::uniform_real_distribution's mapping is not.
double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// Uniform integer in [0, n) from raw draws, by rejection so every value is equally likely.
std::uint64_t uniformBelow(std::mt19937_64& rng, std::uint64_t n) {
  const std::uint64_t limit =
      std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % n;
  std::uint64_t x = rng();
  while (x >= limit) x = rng();
  return x % n;
}

std::int64_t capacityOf(const std::array<int, 3>& cells) {
  return static_cast<std::int64_t>(cells[0]) * cells[1] * cells[2];
}

std::string inRegion(const char* axis, const LoosePackingParams& p, int a) {
  return std::string(axis) + " extent " + formatValue(p.box_max[a] - p.box_min[a]) +
         " m (box_min." + axis + " = " + formatValue(p.box_min[a]) + " m to box_max." + axis +
         " = " + formatValue(p.box_max[a]) + " m)";
}

}  // namespace

double latticeSpacing(const LoosePackingParams& p) { return 2.0 * p.r_max * (1.0 + p.gap); }

std::array<int, 3> latticeCells(const LoosePackingParams& p) {
  const double cell = latticeSpacing(p) * (1.0 + kSlack);
  std::array<int, 3> n{};
  for (int a = 0; a < 3; ++a) {
    const double cells = std::floor((p.box_max[a] - p.box_min[a]) / cell);
    // Clamped so that absurd regions produce a capacity message, not an overflow.
    n[a] = cells > 0.0 ? static_cast<int>(std::min(cells, 1e9)) : 0;
  }
  return n;
}

double requiredHeight(const LoosePackingParams& p) {
  const auto cells = latticeCells(p);
  const std::int64_t per_layer = static_cast<std::int64_t>(cells[0]) * cells[1];
  SUBGRADE_ASSERT(per_layer > 0 && p.count > 0, "requiredHeight: needs a footprint and a count");
  const std::int64_t layers = (p.count + per_layer - 1) / per_layer;
  // Twice the slack latticeCells uses, so that latticeCells finds exactly `layers` layers.
  return static_cast<double>(layers) * latticeSpacing(p) * (1.0 + 2.0 * kSlack);
}

std::vector<std::string> validate(const LoosePackingParams& p) {
  Problems problems;
  const auto positiveFinite = [&](const char* name, double v) {
    if (!(std::isfinite(v) && v > 0.0))
      problems.add(std::string(name) + " = " + formatValue(v) + " m, must be finite and > 0");
  };
  positiveFinite("r_min", p.r_min);
  positiveFinite("r_max", p.r_max);
  if (p.r_min > p.r_max)
    problems.add("r_min = " + formatValue(p.r_min) + " m is greater than r_max = " +
                 formatValue(p.r_max) + " m, the radius range is inverted");
  if (!(std::isfinite(p.gap) && p.gap >= 0.0))
    problems.add("gap = " + formatValue(p.gap) + ", must be finite and >= 0");
  if (!(p.jitter >= 0.0 && p.jitter <= 1.0))
    problems.add("jitter = " + formatValue(p.jitter) + ", must be in [0, 1]");
  if (p.count < 0) problems.add("count = " + std::to_string(p.count) + ", must be >= 0 (0 = fill)");
  bool region_ok = true;
  const char* axes[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    if (!(std::isfinite(p.box_min[a]) && std::isfinite(p.box_max[a]) &&
          p.box_max[a] > p.box_min[a])) {
      problems.add("region " + inRegion(axes[a], p, a) +
                   ": box_max must be finite and greater than box_min");
      region_ok = false;
    }
  }
  if (!problems.empty() || !region_ok) return problems.items();

  const double s = latticeSpacing(p);
  const auto cells = latticeCells(p);
  bool fits = true;
  for (int a = 0; a < 3; ++a) {
    if (cells[a] < 1) {
      problems.add("region " + inRegion(axes[a], p, a) + " is smaller than one lattice cell of " +
                   formatValue(s) + " m = 2 r_max (1 + gap)");
      fits = false;
    }
  }
  if (fits) {
    const std::int64_t capacity = capacityOf(cells);
    const std::string lattice = std::to_string(cells[0]) + " x " + std::to_string(cells[1]) +
                                " x " + std::to_string(cells[2]) + " cells of " + formatValue(s) +
                                " m";
    if (p.count > capacity)
      problems.add("count = " + std::to_string(p.count) + " does not fit: the region holds " +
                   std::to_string(capacity) + " spheres (" + lattice + ")");
    const std::int64_t wanted = p.count > 0 ? p.count : capacity;
    if (wanted > kMaxSpheres)
      problems.add((p.count > 0 ? "count = " : "filling the region (count = 0) means ") +
                   std::to_string(wanted) + " spheres, more than the limit " +
                   std::to_string(kMaxSpheres));
  }
  return problems.items();
}

std::vector<Sphere> generateLoosePacking(const LoosePackingParams& p) {
  {
    Problems problems;
    problems.addAll(validate(p));
    problems.throwIfAny();
  }
  const double s = latticeSpacing(p);
  const auto cells = latticeCells(p);
  const std::int64_t n = p.count > 0 ? p.count : capacityOf(cells);
  // Lattice centred horizontally (equal margins to opposite walls), resting on the region's floor.
  const Vec3 origin(p.box_min.x() + 0.5 * (p.box_max.x() - p.box_min.x() - cells[0] * s),
                    p.box_min.y() + 0.5 * (p.box_max.y() - p.box_min.y() - cells[1] * s),
                    p.box_min.z());

  std::mt19937_64 rng(p.seed);
  const std::int64_t per_layer = static_cast<std::int64_t>(cells[0]) * cells[1];
  // Whole layers from the bottom; the cells of a partial top layer are a random subset of it
  // (partial Fisher-Yates), so the layer thins out evenly instead of ending in one corner.
  std::vector<std::int64_t> cell_ids(static_cast<std::size_t>(n));
  const std::int64_t full = (n / per_layer) * per_layer;
  for (std::int64_t i = 0; i < full; ++i) cell_ids[i] = i;
  if (n > full) {
    std::vector<std::int64_t> top(static_cast<std::size_t>(per_layer));
    for (std::int64_t k = 0; k < per_layer; ++k) top[k] = full + k;
    const std::int64_t rest = n - full;
    for (std::int64_t k = 0; k < rest; ++k) {
      const auto pick = k + static_cast<std::int64_t>(
                                uniformBelow(rng, static_cast<std::uint64_t>(per_layer - k)));
      std::swap(top[k], top[pick]);
    }
    std::sort(top.begin(), top.begin() + rest);
    std::copy(top.begin(), top.begin() + rest, cell_ids.begin() + full);
  }

  std::vector<Sphere> spheres;
  spheres.reserve(static_cast<std::size_t>(n));
  for (const std::int64_t i : cell_ids) {
    const std::int64_t iz = i / per_layer;
    const std::int64_t iy = (i % per_layer) / cells[0];
    const std::int64_t ix = i % cells[0];
    Sphere sp;
    sp.radius = p.r_min + (p.r_max - p.r_min) * uniform01(rng);
    // Uniform in the unit ball by rejection (accepts pi/6 of the draws).
    Vec3 u;
    do {
      u = Vec3(2.0 * uniform01(rng) - 1.0, 2.0 * uniform01(rng) - 1.0, 2.0 * uniform01(rng) - 1.0);
    } while (u.squaredNorm() > 1.0);
    // |displacement| <= jitter (s/2 - r): then r + |d| <= s/2, the sphere stays in its own cell
    // (cube of side s), hence inside the region and apart from every other sphere. Two lattice
    // neighbours stay at distance >= s - d_i - d_j >= r_i + r_j + (1 - jitter)(s - r_i - r_j).
    const double room = p.jitter * (0.5 * s - sp.radius);
    sp.center = origin +
                s * Vec3(static_cast<double>(ix) + 0.5, static_cast<double>(iy) + 0.5,
                         static_cast<double>(iz) + 0.5) +
                room * u;
    spheres.push_back(sp);
  }
  return spheres;
}

std::vector<std::pair<int, int>> findOverlaps(const std::vector<Sphere>& spheres,
                                              double tolerance) {
  std::vector<std::pair<int, int>> pairs;
  if (spheres.size() < 2) return pairs;
  Vec3 lo = spheres.front().center;
  Vec3 hi = lo;
  double r_max = 0.0;
  for (const Sphere& sp : spheres) {
    SUBGRADE_ASSERT(sp.center.allFinite() && std::isfinite(sp.radius),
                    "findOverlaps: non-finite sphere");
    lo = lo.cwiseMin(sp.center);
    hi = hi.cwiseMax(sp.center);
    r_max = std::max(r_max, sp.radius);
  }
  // Cells at least one largest diameter wide: overlapping spheres lie in the same or adjacent
  // cells. Wider if needed so that each axis needs at most 2^20 cells (21-bit key fields).
  const double extent = (hi - lo).maxCoeff();
  const double h = std::max({2.0 * r_max, extent / double(1 << 20), 1e-300});
  const auto cellOf = [&](const Vec3& c) {
    return std::array<std::int64_t, 3>{static_cast<std::int64_t>((c.x() - lo.x()) / h),
                                       static_cast<std::int64_t>((c.y() - lo.y()) / h),
                                       static_cast<std::int64_t>((c.z() - lo.z()) / h)};
  };
  const auto key = [](std::int64_t x, std::int64_t y, std::int64_t z) {
    return static_cast<std::uint64_t>(x) | (static_cast<std::uint64_t>(y) << 21) |
           (static_cast<std::uint64_t>(z) << 42);
  };
  // Spheres sorted by cell key; the map gives each occupied cell's range in that order.
  const int n = static_cast<int>(spheres.size());
  std::vector<std::pair<std::uint64_t, int>> order(spheres.size());
  for (int i = 0; i < n; ++i) {
    const auto c = cellOf(spheres[i].center);
    order[i] = {key(c[0], c[1], c[2]), i};
  }
  std::sort(order.begin(), order.end());
  std::unordered_map<std::uint64_t, std::pair<int, int>> ranges;
  ranges.reserve(order.size());
  for (int b = 0; b < n;) {
    int e = b;
    while (e < n && order[e].first == order[b].first) ++e;
    ranges[order[b].first] = {b, e};
    b = e;
  }
  for (int i = 0; i < n; ++i) {
    const Sphere& a = spheres[i];
    const auto c = cellOf(a.center);
    for (std::int64_t dz = -1; dz <= 1; ++dz)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dx = -1; dx <= 1; ++dx) {
          const std::int64_t x = c[0] + dx, y = c[1] + dy, z = c[2] + dz;
          if (x < 0 || y < 0 || z < 0) continue;
          const auto it = ranges.find(key(x, y, z));
          if (it == ranges.end()) continue;
          for (int k = it->second.first; k < it->second.second; ++k) {
            const int j = order[k].second;
            if (j <= i) continue;
            const double reach = a.radius + spheres[j].radius - tolerance;
            if (reach > 0.0 && (spheres[j].center - a.center).squaredNorm() < reach * reach)
              pairs.emplace_back(i, j);
          }
        }
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

}  // namespace subgrade::scenarios
