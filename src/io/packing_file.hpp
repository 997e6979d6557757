#pragma once
/// The packing file format: '#' header lines, then one sphere per line "x y z r" [m] (the
/// benchmark packings, exported specimens; Yade's export.textExt reads and writes the same).
#include <filesystem>
#include <vector>

#include "core/sphere.hpp"

namespace subgrade::io {

/// Writes a packing file: '#' header lines, then "x y z r" per sphere [m] with 17 significant
/// digits (reads back bit-identical). Written to a temporary file and renamed, so a failure
/// leaves no partial file. Throws IoError when the file cannot be written.
void writePackingFile(const std::filesystem::path& path, const std::vector<Sphere>& spheres);

/// Reads a packing file: blank lines and lines starting with '#' are skipped, every other line
/// must be exactly four finite numbers "x y z r" [m] with r > 0. Throws IoError when the file
/// cannot be read, InputError listing every bad line (number and content) or an empty packing.
std::vector<Sphere> readPackingFile(const std::filesystem::path& path);

}  // namespace subgrade::io
