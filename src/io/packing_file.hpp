#pragma once
/// The packing file format: '#' header lines, then one sphere per line "x y z r" [m] (the
/// benchmark packings, exported specimens; Yade's export.textExt reads and writes the same).
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "core/sphere.hpp"

namespace subgrade::io {

/// Writes a packing file: '#' header lines, then "x y z r" per sphere [m] with 17 significant
/// digits (reads back bit-identical). Written to a temporary file and renamed, so a failure
/// leaves no partial file. Throws IoError when the file cannot be written.
void writePackingFile(const std::filesystem::path& path, const std::vector<Sphere>& spheres);

/// The same with the given header lines instead of the default one, each written after "# ".
void writePackingFile(const std::filesystem::path& path, const std::vector<Sphere>& spheres,
                      const std::vector<std::string>& header);

/// A packing as read: its spheres and the line of the file each came from (1-based).
struct PackingFile {
  std::vector<Sphere> spheres;     ///< in file order [m]
  std::vector<std::size_t> lines;  ///< the file's line number of each sphere [-]
};

/// Reads a packing file: blank lines and lines starting with '#' are skipped, every other line
/// must be exactly four finite numbers "x y z r" [m] with r > 0. Throws IoError when the file
/// cannot be read, InputError listing every bad line (number and content) or an empty packing.
PackingFile readPackingFileLines(const std::filesystem::path& path);

/// readPackingFileLines without the line numbers [m].
std::vector<Sphere> readPackingFile(const std::filesystem::path& path);

/// A hash of the spheres themselves (x, y, z, r bitwise, in order; comments, spacing and the
/// path aside): 16 hex digits of FNV-1a 64. Equal for a file and its exact re-export.
std::string packingHash(const std::vector<Sphere>& spheres);

}  // namespace subgrade::io
