#pragma once
/// Legacy VTK files (".vtk", "# vtk DataFile Version 3.0") for ParaView, BINARY encoding.
///
/// The legacy format requires binary data in big-endian byte order: coordinates and arrays are
/// written as 64-bit IEEE doubles ("double"), connectivity as 32-bit signed integers ("int"),
/// each binary block followed by one '\n'. Version 3.0 (count-prefixed cells) is chosen over 5.1
/// (OFFSETS/CONNECTIVITY) because every VTK reader since 2000 understands it.
///
/// Every file is written through OutputFile: it appears whole or not at all. All input is
/// validated before the file is opened (InputError listing every problem, nothing written).
///
/// Viewing particles in ParaView: open the file, add a Glyph filter, Glyph Type "Sphere",
/// Scale Array "radius", Scale Factor 2 (the sphere source has radius 0.5, i.e. a diameter of 1
/// per unit of the array), Glyph Mode "All Points"; colour by any point array.
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace subgrade::io {

/// A named scalar array, one value per point (or per cell). Name: 1-255 characters, no
/// whitespace and no '%' (legacy readers decode "%xx" escapes), unique within the file. Unit:
/// whatever the values hold (SI).
struct VtkScalarField {
  std::string name;            ///< array name shown in ParaView, e.g. "radius"
  std::vector<double> values;  ///< one per point or cell [SI unit of the quantity]
};

/// A named 3-vector array, one value per point. Same naming rules as VtkScalarField.
struct VtkVectorField {
  std::string name;          ///< array name shown in ParaView, e.g. "velocity"
  std::vector<Vec3> values;  ///< one per point [SI unit of the quantity]
};

/// A named integer array, one value per point (e.g. the body id). Names: 1-255 characters, no
/// whitespace and none of " < > &, unique within the file (the same rule for every array here;
/// the legacy files also refuse '%').
struct VtkIntField {
  std::string name;                  ///< array name shown in ParaView, e.g. "id"
  std::vector<std::int32_t> values;  ///< one per point [-]
};

/// Particles as POLYDATA: POINTS [m], one VERTICES cell per point (so ParaView renders them
/// without a filter), POINT_DATA with the scalar, then the integer ("SCALARS NAME int 1"), then
/// the vector arrays. Throws InputError if an array's size differs from points.size(), a name is
/// empty, has whitespace or '%', is longer than 255 characters or is repeated, or the title has a
/// line break or more than 255 characters; IoError if the file cannot be written (no file is left
/// behind).
void writeVtkPoints(const std::filesystem::path& file, const std::vector<Vec3>& points,
                    const std::vector<VtkScalarField>& scalars,
                    const std::vector<VtkVectorField>& vectors, const std::string& title,
                    const std::vector<VtkIntField>& ints = {});

/// Axis-aligned boxes (the tiles) as an UNSTRUCTURED_GRID of VTK_HEXAHEDRON cells (type 12),
/// 8 corners per box, no shared points, CELL_DATA with the scalar arrays (e.g. "Fz" [N]).
/// centres [m] and half_extents [m] must have the same size and every half extent must be
/// finite and >= 0; other rules and errors as writeVtkPoints (array sizes = number of boxes).
void writeVtkBoxes(const std::filesystem::path& file, const std::vector<Vec3>& centres,
                   const std::vector<Vec3>& half_extents,
                   const std::vector<VtkScalarField>& cell_scalars, const std::string& title);

/// A triangle mesh (the plate) as POLYDATA POLYGONS: vertices [m], triangles as indices into
/// vertices (each in [0, vertices.size())). Errors as writeVtkPoints.
void writeVtkMesh(const std::filesystem::path& file, const std::vector<Vec3>& vertices,
                  const std::vector<std::array<int, 3>>& triangles, const std::string& title);

}  // namespace subgrade::io
