#pragma once
/// Loose, non-overlapping sphere packings: the granular layer of paper §2.3 before settling, and
/// the benchmark packings (their file format is io/packing_file.hpp).
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "core/sphere.hpp"
#include "core/types.hpp"

namespace subgrade::scenarios {

/// A jittered cubic lattice of spheres with random radii, filled layer by layer from the bottom.
struct LoosePackingParams {
  double r_min = 0.008;                ///< smallest radius [m] (paper §2.3)
  double r_max = 0.012;                ///< largest radius [m] (paper §2.3)
  Vec3 box_min = Vec3::Zero();         ///< lower corner of the region every sphere lies in [m]
  Vec3 box_max = Vec3(1.0, 1.0, 1.0);  ///< upper corner of that region [m]
  int count = 0;                       ///< number of spheres [-]; 0 = fill the whole region
  double gap = 0.1;                    ///< lattice spacing = 2 r_max (1 + gap) [-], >= 0
  double jitter = 0.5;     ///< centre displacement, fraction of the free room [-], [0, 1]
  std::uint64_t seed = 1;  ///< seed of the std::mt19937_64 stream [-]
};

/// Every problem with `p`, one message each naming the parameter, its value and the allowed range
/// (empty: valid): radii not positive and finite or inverted, gap or jitter out of range, a region
/// smaller than one lattice cell, a count beyond the region's capacity.
std::vector<std::string> validate(const LoosePackingParams& p);

/// Lattice spacing 2 r_max (1 + gap) [m].
double latticeSpacing(const LoosePackingParams& p);

/// Lattice cells along x, y, z [-] that fit in the region (each cell is a cube of latticeSpacing).
std::array<int, 3> latticeCells(const LoosePackingParams& p);

/// Height [m] of a region of the given footprint that holds `p.count` spheres (whole layers of
/// latticeCells x * y), for box_max.z = box_min.z + that height; ignores p.box_max.z.
double requiredHeight(const LoosePackingParams& p);

/// The packing of a valid `p` (throws InputError otherwise): lattice points at cell centres, the
/// lattice centred horizontally in the region and starting at its bottom; radius uniform in
/// [r_min, r_max]; each centre displaced by a uniform random vector in the ball of radius
/// jitter * (s/2 - r) (s the spacing), so every sphere stays inside its own cell: no two spheres
/// overlap and all lie inside the region. Whole layers are filled from the bottom; a partial top
/// layer occupies a random subset of its cells. Spheres are ordered by cell (layer, row, column).
/// Deterministic for a seed on every platform (own uniforms from the raw 64-bit output of
/// std::mt19937_64, no std::uniform_real_distribution).
std::vector<Sphere> generateLoosePacking(const LoosePackingParams& p);

/// Pairs (i, j), i < j, of spheres that overlap by more than `tolerance` [m] (distance of the
/// centres < r_i + r_j - tolerance), sorted; O(N) expected with a hashed cell grid.
std::vector<std::pair<int, int>> findOverlaps(const std::vector<Sphere>& spheres,
                                              double tolerance = 0.0);

}  // namespace subgrade::scenarios
