#include "io/vtk_writer.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>

#include "core/error.hpp"

namespace {

using subgrade::InputError;
using subgrade::IoError;
using subgrade::Vec3;
using subgrade::io::VtkScalarField;
using subgrade::io::VtkVectorField;
namespace fs = std::filesystem;

fs::path tempPath(const std::string& name) {
  return fs::temp_directory_path() / ("subgrade_vtk_writer_test_" + name);
}

// Reads a legacy VTK file back the way a reader must: text lines up to '\n', binary blocks of a
// length known from the preceding line, decoded big-endian here independently of the writer.
class VtkReader {
 public:
  explicit VtkReader(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    m_bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  bool atEnd() const { return m_pos == m_bytes.size(); }
  std::size_t size() const { return m_bytes.size(); }
  std::string line() {
    const std::size_t end = m_bytes.find('\n', m_pos);
    if (end == std::string::npos) {
      ADD_FAILURE() << "no line break after byte " << m_pos;
      m_pos = m_bytes.size();
      return {};
    }
    std::string s = m_bytes.substr(m_pos, end - m_pos);
    m_pos = end + 1;
    return s;
  }
  // A binary block of n bytes followed by the '\n' the format puts after it; false if the file
  // is too short or the block is not followed by exactly one '\n'.
  bool block(std::size_t n) {
    if (m_pos + n + 1 > m_bytes.size() || m_bytes[m_pos + n] != '\n') return false;
    m_block = m_pos;
    m_pos += n + 1;
    return true;
  }
  std::uint64_t bigEndian(std::size_t offset, int bytes) const {
    std::uint64_t v = 0;
    for (int k = 0; k < bytes; ++k)
      v = (v << 8) |
          static_cast<unsigned char>(m_bytes[m_block + offset + static_cast<std::size_t>(k)]);
    return v;
  }
  double blockDouble(std::size_t i) const { return std::bit_cast<double>(bigEndian(8 * i, 8)); }
  std::int32_t blockInt(std::size_t i) const {
    return std::bit_cast<std::int32_t>(static_cast<std::uint32_t>(bigEndian(4 * i, 4)));
  }

 private:
  std::string m_bytes;
  std::size_t m_pos = 0, m_block = 0;
};

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }

void expectNoFile(const fs::path& p) {
  EXPECT_FALSE(fs::exists(p)) << p;
  fs::path partial = p;
  partial += ".partial";
  EXPECT_FALSE(fs::exists(partial)) << partial;
}

TEST(VtkPoints, FileHasTheLegacyHeaderCountsAndBigEndianValues) {
  const fs::path p = tempPath("points.vtk");
  // Values whose bytes differ, so a wrong byte order or a float-for-double mix-up shows.
  const std::vector<Vec3> points = {{0.125, -1.5, 3.0e-3}, {1.0 / 3.0, 2.0, -0.0}, {7.0, 8.0, 9.5}};
  const std::vector<VtkScalarField> scalars = {{"radius", {0.01, 0.011, 0.0095}},
                                               {"id", {0.0, 1.0, 2.0}}};
  const std::vector<VtkVectorField> vectors = {
      {"velocity", {{1, 2, 3}, {-4, 5, -6}, {std::numeric_limits<double>::quiet_NaN(), 0, 1e300}}}};
  subgrade::io::writeVtkPoints(p, points, scalars, vectors, "subgrade particles t=2 s");

  VtkReader r(p);
  EXPECT_EQ(r.line(), "# vtk DataFile Version 3.0");
  EXPECT_EQ(r.line(), "subgrade particles t=2 s");
  EXPECT_EQ(r.line(), "BINARY");
  EXPECT_EQ(r.line(), "DATASET POLYDATA");
  EXPECT_EQ(r.line(), "POINTS 3 double");
  ASSERT_TRUE(r.block(3 * 3 * 8));
  for (std::size_t i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(bits(r.blockDouble(3 * i + static_cast<std::size_t>(k))), bits(points[i][k]));
  EXPECT_EQ(r.line(), "VERTICES 3 6");
  ASSERT_TRUE(r.block(6 * 4));
  for (std::int32_t i = 0; i < 3; ++i) {
    EXPECT_EQ(r.blockInt(2 * static_cast<std::size_t>(i)), 1);
    EXPECT_EQ(r.blockInt(2 * static_cast<std::size_t>(i) + 1), i);
  }
  EXPECT_EQ(r.line(), "POINT_DATA 3");
  for (const auto& f : scalars) {
    EXPECT_EQ(r.line(), "SCALARS " + f.name + " double 1");
    EXPECT_EQ(r.line(), "LOOKUP_TABLE default");
    ASSERT_TRUE(r.block(3 * 8));
    for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(bits(r.blockDouble(i)), bits(f.values[i]));
  }
  EXPECT_EQ(r.line(), "VECTORS velocity double");
  ASSERT_TRUE(r.block(3 * 3 * 8));
  for (std::size_t i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(bits(r.blockDouble(3 * i + static_cast<std::size_t>(k))),
                bits(vectors[0].values[i][k]));
  EXPECT_TRUE(r.atEnd()) << "bytes after the last array";
  // Spot check of the byte order itself: 0.125 = 0x3FC0000000000000, big-endian starts 0x3F 0xC0.
  std::ifstream in(p, std::ios::binary);
  const std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t first = all.find("POINTS 3 double\n") + 16;
  EXPECT_EQ(static_cast<unsigned char>(all[first]), 0x3F);
  EXPECT_EQ(static_cast<unsigned char>(all[first + 1]), 0xC0);
  fs::remove(p);
}

TEST(VtkPoints, WithoutArraysHasNoPointData) {
  const fs::path p = tempPath("bare.vtk");
  subgrade::io::writeVtkPoints(p, {{1, 2, 3}}, {}, {}, "bare");
  VtkReader r(p);
  for (int i = 0; i < 4; ++i) r.line();
  EXPECT_EQ(r.line(), "POINTS 1 double");
  ASSERT_TRUE(r.block(24));
  EXPECT_EQ(r.line(), "VERTICES 1 2");
  ASSERT_TRUE(r.block(8));
  EXPECT_TRUE(r.atEnd());
  fs::remove(p);
}

TEST(VtkPoints, ArraySizeMismatchAndBadNamesAreAllReportedAndNothingIsWritten) {
  const fs::path p = tempPath("mismatch.vtk");
  fs::remove(p);
  const std::vector<Vec3> points(4, Vec3::Zero());
  try {
    subgrade::io::writeVtkPoints(p, points,
                                 {{"radius", {1.0, 2.0, 3.0}}, {"my radius", {1, 2, 3, 4}}},
                                 {{"velocity", std::vector<Vec3>(5, Vec3::Zero())},
                                  {"radius", std::vector<Vec3>(4, Vec3::Zero())}},
                                 "two\nlines");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    const auto& problems = e.problems();
    ASSERT_EQ(problems.size(), 5u) << e.what();
    auto has = [&](const std::string& text) {
      for (const auto& s : problems)
        if (s.find(text) != std::string::npos) return true;
      return false;
    };
    EXPECT_TRUE(has("\"radius\": 3 values, must be 4")) << e.what();
    EXPECT_TRUE(has("\"my radius\": must not contain whitespace")) << e.what();
    EXPECT_TRUE(has("\"velocity\": 5 values, must be 4")) << e.what();
    EXPECT_TRUE(has("\"radius\": used twice")) << e.what();
    EXPECT_TRUE(has("single line")) << e.what();
    EXPECT_TRUE(has(p.string())) << "the file is named";
  }
  expectNoFile(p);
}

TEST(VtkPoints, PercentInANameIsAnInputError) {
  const fs::path p = tempPath("percent.vtk");
  fs::remove(p);
  try {
    subgrade::io::writeVtkPoints(p, {{0, 0, 0}}, {}, {{"u%20z", {{0, 0, 0}}}}, "t");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    ASSERT_EQ(e.problems().size(), 1u) << e.what();
    EXPECT_NE(std::string(e.what()).find("\"u%20z\": must not contain '%'"), std::string::npos)
        << e.what();
  }
  expectNoFile(p);
}

TEST(VtkPoints, IntegerArraysFollowTheScalarsAsBigEndianInts) {
  const fs::path p = tempPath("ints.vtk");
  const std::vector<Vec3> points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const std::vector<std::int32_t> ids = {3, -70000, 2147483647};
  subgrade::io::writeVtkPoints(p, points, {{"radius", {0.1, 0.2, 0.3}}},
                               {{"velocity", std::vector<Vec3>(3, Vec3::Zero())}}, "ints",
                               {{"id", ids}});
  VtkReader r(p);
  for (int i = 0; i < 4; ++i) r.line();
  EXPECT_EQ(r.line(), "POINTS 3 double");
  ASSERT_TRUE(r.block(3 * 3 * 8));
  EXPECT_EQ(r.line(), "VERTICES 3 6");
  ASSERT_TRUE(r.block(6 * 4));
  EXPECT_EQ(r.line(), "POINT_DATA 3");
  EXPECT_EQ(r.line(), "SCALARS radius double 1");
  EXPECT_EQ(r.line(), "LOOKUP_TABLE default");
  ASSERT_TRUE(r.block(3 * 8));
  EXPECT_EQ(r.line(), "SCALARS id int 1");
  EXPECT_EQ(r.line(), "LOOKUP_TABLE default");
  ASSERT_TRUE(r.block(3 * 4));
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(r.blockInt(i), ids[i]);
  EXPECT_EQ(r.line(), "VECTORS velocity double");
  ASSERT_TRUE(r.block(3 * 3 * 8));
  EXPECT_TRUE(r.atEnd());
  fs::remove(p);
  // Checked like the other arrays: the size, and a name used twice.
  try {
    subgrade::io::writeVtkPoints(p, points, {{"id", {1, 2, 3}}}, {}, "t", {{"id", {1, 2}}});
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.problems().size(), 2u) << e.what();
    EXPECT_NE(std::string(e.what()).find("\"id\": 2 values, must be 3"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("\"id\": used twice"), std::string::npos);
  }
  expectNoFile(p);
}

TEST(VtkPoints, UnwritablePathThrowsIoErrorAndLeavesNoFile) {
  const fs::path p = tempPath("no_such_dir") / "points.vtk";
  EXPECT_THROW(subgrade::io::writeVtkPoints(p, {{0, 0, 0}}, {{"radius", {1.0}}}, {}, "t"), IoError);
  expectNoFile(p);
}

TEST(VtkBoxes, HexahedraHaveTheCornersInVtkOrderAndCellData) {
  const fs::path p = tempPath("boxes.vtk");
  const std::vector<Vec3> centres = {{0.0125, 0.0125, -0.025}, {0.0375, 0.0125, -0.025}};
  const std::vector<Vec3> half = {{0.0125, 0.0125, 0.025}, {0.0125, 0.0125, 0.025}};
  const std::vector<VtkScalarField> data = {{"Fz", {12.5, -3.0}}, {"uz", {-1e-4, 0.0}}};
  subgrade::io::writeVtkBoxes(p, centres, half, data, "tiles");

  VtkReader r(p);
  EXPECT_EQ(r.line(), "# vtk DataFile Version 3.0");
  EXPECT_EQ(r.line(), "tiles");
  EXPECT_EQ(r.line(), "BINARY");
  EXPECT_EQ(r.line(), "DATASET UNSTRUCTURED_GRID");
  EXPECT_EQ(r.line(), "POINTS 16 double");
  ASSERT_TRUE(r.block(16 * 3 * 8));
  for (std::size_t b = 0; b < 2; ++b) {
    Vec3 c[8];
    for (std::size_t k = 0; k < 8; ++k)
      c[k] = Vec3(r.blockDouble(3 * (8 * b + k)), r.blockDouble(3 * (8 * b + k) + 1),
                  r.blockDouble(3 * (8 * b + k) + 2));
    // Every corner is centre +- half extent in each axis; the 8 are distinct.
    for (std::size_t k = 0; k < 8; ++k) {
      const Vec3 d = (c[k] - centres[b]).cwiseAbs();
      EXPECT_NEAR((d - half[b]).norm(), 0.0, 1e-15)
          << "box " << b << " corner " << k;  // one rounding
      for (std::size_t m = 0; m < k; ++m) EXPECT_GT((c[k] - c[m]).norm(), 1e-3);
    }
    // VTK_HEXAHEDRON: 0-1-2-3 a face whose right-hand normal points to the face 4-5-6-7, and
    // corner k + 4 directly above corner k.
    const Vec3 n = (c[1] - c[0]).cross(c[2] - c[0]);
    EXPECT_GT(n.dot(c[4] - c[0]), 0.0);
    for (std::size_t k = 0; k < 4; ++k) {
      EXPECT_EQ(c[k + 4].x(), c[k].x());
      EXPECT_EQ(c[k + 4].y(), c[k].y());
      EXPECT_GT(c[k + 4].z(), c[k].z());
    }
    // Bottom face is a convex quad traversed in order: consecutive edges turn the same way.
    for (std::size_t k = 0; k < 4; ++k) {
      const Vec3 e1 = c[(k + 1) % 4] - c[k], e2 = c[(k + 2) % 4] - c[(k + 1) % 4];
      EXPECT_GT(e1.cross(e2).z(), 0.0);
    }
  }
  EXPECT_EQ(r.line(), "CELLS 2 18");
  ASSERT_TRUE(r.block(18 * 4));
  for (std::size_t b = 0; b < 2; ++b) {
    EXPECT_EQ(r.blockInt(9 * b), 8);
    for (std::size_t k = 0; k < 8; ++k)
      EXPECT_EQ(r.blockInt(9 * b + 1 + k), static_cast<std::int32_t>(8 * b + k));
  }
  EXPECT_EQ(r.line(), "CELL_TYPES 2");
  ASSERT_TRUE(r.block(2 * 4));
  EXPECT_EQ(r.blockInt(0), 12);
  EXPECT_EQ(r.blockInt(1), 12);
  EXPECT_EQ(r.line(), "CELL_DATA 2");
  for (const auto& f : data) {
    EXPECT_EQ(r.line(), "SCALARS " + f.name + " double 1");
    EXPECT_EQ(r.line(), "LOOKUP_TABLE default");
    ASSERT_TRUE(r.block(2 * 8));
    EXPECT_EQ(bits(r.blockDouble(0)), bits(f.values[0]));
    EXPECT_EQ(bits(r.blockDouble(1)), bits(f.values[1]));
  }
  EXPECT_TRUE(r.atEnd());
  fs::remove(p);
}

TEST(VtkBoxes, MismatchedSizesAndNegativeExtentsAreInputErrors) {
  const fs::path p = tempPath("badboxes.vtk");
  fs::remove(p);
  try {
    subgrade::io::writeVtkBoxes(p, {{0, 0, 0}, {1, 0, 0}}, {{1, 1, 1}, {1, -1, 1}, {1, 1, 1}},
                                {{"Fz", {1.0}}}, "tiles");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    ASSERT_EQ(e.problems().size(), 3u) << e.what();
    const std::string all = e.what();
    EXPECT_NE(all.find("half_extents: 3 values, must be 2"), std::string::npos) << all;
    EXPECT_NE(all.find("half_extents[1]"), std::string::npos) << all;
    EXPECT_NE(all.find("\"Fz\": 1 values, must be 2"), std::string::npos) << all;
  }
  expectNoFile(p);
}

TEST(VtkMesh, PolygonsListTheTrianglesOfTheMesh) {
  const fs::path p = tempPath("mesh.vtk");
  const std::vector<Vec3> v = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const std::vector<std::array<int, 3>> t = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  subgrade::io::writeVtkMesh(p, v, t, "plate");
  VtkReader r(p);
  EXPECT_EQ(r.line(), "# vtk DataFile Version 3.0");
  EXPECT_EQ(r.line(), "plate");
  EXPECT_EQ(r.line(), "BINARY");
  EXPECT_EQ(r.line(), "DATASET POLYDATA");
  EXPECT_EQ(r.line(), "POINTS 4 double");
  ASSERT_TRUE(r.block(4 * 3 * 8));
  for (std::size_t i = 0; i < 4; ++i)
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(r.blockDouble(3 * i + static_cast<std::size_t>(k)), v[i][k]);
  EXPECT_EQ(r.line(), "POLYGONS 4 16");
  ASSERT_TRUE(r.block(16 * 4));
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(r.blockInt(4 * i), 3);
    for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(r.blockInt(4 * i + 1 + k), t[i][k]);
  }
  EXPECT_TRUE(r.atEnd());
  fs::remove(p);
}

TEST(VtkMesh, OutOfRangeIndicesAreInputErrors) {
  const fs::path p = tempPath("badmesh.vtk");
  fs::remove(p);
  try {
    subgrade::io::writeVtkMesh(p, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}},
                               {{0, 1, 2}, {0, 1, 3}, {-1, 1, 2}}, "plate");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    ASSERT_EQ(e.problems().size(), 2u) << e.what();
    EXPECT_NE(std::string(e.what()).find("triangles[1] = (0, 1, 3)"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("triangles[2] = (-1, 1, 2)"), std::string::npos)
        << e.what();
  }
  expectNoFile(p);
}

}  // namespace
