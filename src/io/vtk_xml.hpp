#pragma once
/// XML VTK files for ParaView time series: PolyData (".vtp") and UnstructuredGrid (".vtu") with
/// the data in one raw binary AppendedData block, and ".pvd" collections that list the frames of
/// a series with their times. The legacy writer (vtk_writer.hpp) stays for the final states.
///
/// Layout written (VTK XML format version 1.0, header_type UInt64, the host's byte order, which
/// the byte_order attribute states): every DataArray has format="appended" and an offset into
/// the bytes after the '_' of <AppendedData encoding="raw">; each block there is a UInt64 byte
/// count followed by the values. Points and floating-point arrays are Float32 (a series is for
/// viewing: 7 significant digits, 0.1 um on a 1 m box; the exact state is in particles.csv and
/// the checkpoints), ids Int32, cell types UInt8. The frame's simulated time is a FieldData
/// array "TimeValue" (Float64, ascii), which ParaView shows when a single file is opened.
///
/// Every file is written through OutputFile (whole or not at all), so a killed run leaves each
/// frame and each .pvd either complete or absent. Input is validated before anything is opened
/// (InputError listing every problem, prefixed with the file).
#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/types.hpp"
#include "io/vtk_writer.hpp"

namespace subgrade::io {

/// Points (the particles) as PolyData with one vertex cell per point, PointData: the scalar,
/// vector and integer arrays. time: the frame's simulated time [s], finite. Throws InputError for
/// a size mismatch, a bad or repeated name, a non-finite time; IoError if it cannot be written.
void writeVtpPoints(const std::filesystem::path& file, const std::vector<Vec3>& points,
                    const std::vector<VtkScalarField>& scalars,
                    const std::vector<VtkVectorField>& vectors,
                    const std::vector<VtkIntField>& ints, double time);

/// Axis-aligned boxes (the tiles) as an UnstructuredGrid of VTK_HEXAHEDRON cells (8 own corners
/// each, VTK order), CellData: the scalar arrays (e.g. "Fz" [N], "uz" [m]). Errors as
/// writeVtpPoints, and for half extents that are not finite and >= 0.
void writeVtuBoxes(const std::filesystem::path& file, const std::vector<Vec3>& centres,
                   const std::vector<Vec3>& half_extents,
                   const std::vector<VtkScalarField>& cell_scalars, double time);

/// A triangle mesh (the plate) as PolyData Polys. Errors as writeVtpPoints, and for an index
/// outside [0, vertices.size()).
void writeVtpMesh(const std::filesystem::path& file, const std::vector<Vec3>& vertices,
                  const std::vector<std::array<int, 3>>& triangles, double time);

/// One frame of a series: its time and the file, relative to the .pvd's folder.
struct PvdEntry {
  double time = 0.0;  ///< simulated time [s]
  std::string file;   ///< e.g. "frames/particles_000012.vtp"
};

/// Writes a .pvd collection (times with 17 significant digits: they read back exactly),
/// atomically. Throws InputError for a non-finite time, times not strictly increasing, or a file
/// name with " < > & or a line break; IoError if it cannot be written.
void writePvd(const std::filesystem::path& file, const std::vector<PvdEntry>& entries);

/// Reads a .pvd written by writePvd (or any with <DataSet timestep=".." file=".."/> lines).
/// Throws IoError if it cannot be opened, InputError naming it if a DataSet lacks a time or file.
std::vector<PvdEntry> readPvd(const std::filesystem::path& file);

/// The content of an XML VTK file, as read back by readVtkXml (for tests and checks).
struct VtkXmlFile {
  std::string type;   ///< "PolyData" or "UnstructuredGrid"
  long points = 0;    ///< NumberOfPoints of the piece
  long cells = 0;     ///< NumberOfCells (UnstructuredGrid) or NumberOfVerts + NumberOfPolys
  double time = 0.0;  ///< FieldData TimeValue (NaN if absent) [s]
  struct Array {
    std::string type;            ///< "Float32", "Float64", "Int32", "Int64", "UInt8", "UInt64"
    int components = 1;          ///< NumberOfComponents
    std::vector<double> values;  ///< tuples x components, as doubles
  };
  /// Keyed "Section/Name": "PointData/radius", "CellData/Fz", "Points/Points",
  /// "Verts/connectivity", "Polys/offsets", "Cells/types", "FieldData/TimeValue".
  std::map<std::string, Array> arrays;
};

/// Reads a .vtp/.vtu with appended raw (UInt64 headers) or ascii arrays, in either byte order.
/// Throws IoError if it cannot be opened, InputError naming it for anything malformed (a block
/// beyond the end of the file, a count that is not a whole number of values, an unknown type).
VtkXmlFile readVtkXml(const std::filesystem::path& file);

}  // namespace subgrade::io
