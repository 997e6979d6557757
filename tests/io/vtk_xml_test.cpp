// XML VTK frames and .pvd collections: what is written reads back (counts, arrays, times), the
// appended block is laid out as the format says (checked byte by byte, independently of the
// reader), and bad input writes nothing.
#include "io/vtk_xml.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>

#include "core/error.hpp"

namespace {

using subgrade::InputError;
using subgrade::Vec3;
using namespace subgrade::io;
namespace fs = std::filesystem;

// The pid: test processes of other builds on the same machine must not share files.
fs::path tempPath(const std::string& name) {
  return fs::temp_directory_path() /
         ("subgrade_vtk_xml_test_" + std::to_string(::getpid()) + "_" + name);
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace

TEST(VtkXml, PointsReadBackWithCountsArraysAndTime) {
  const fs::path f = tempPath("points.vtp");
  const std::vector<Vec3> pts{{0.1, 0.2, 0.3}, {1.5, -2.0, 3.25}, {0, 0, 1e-3}};
  writeVtpPoints(f, pts, {{"radius", {0.02, 0.025, 0.03}}},
                 {{"displacement", {{0, 0, -1e-3}, {1e-4, 0, 0}, {0, 0, 0}}},
                  {"velocity", {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}}}},
                 {{"id", {1600, 1601, 1602}}}, 2.025);
  const VtkXmlFile r = readVtkXml(f);
  EXPECT_EQ(r.type, "PolyData");
  EXPECT_EQ(r.points, 3);
  EXPECT_EQ(r.cells, 3);
  EXPECT_DOUBLE_EQ(r.time, 2.025);  // ascii with 17 digits: exact
  ASSERT_TRUE(r.arrays.count("Points/Points"));
  const auto& p = r.arrays.at("Points/Points");
  EXPECT_EQ(p.type, "Float32");
  EXPECT_EQ(p.components, 3);
  ASSERT_EQ(p.values.size(), 9u);
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(p.values[3 * i + k], static_cast<float>(pts[i][k]));  // exact to Float32
  EXPECT_EQ(r.arrays.at("PointData/radius").values, (std::vector<double>{0.02f, 0.025f, 0.03f}));
  EXPECT_EQ(r.arrays.at("PointData/velocity").components, 3);
  EXPECT_EQ(r.arrays.at("PointData/velocity").values.at(5), 6.0);
  EXPECT_EQ(r.arrays.at("PointData/displacement").values.at(2), static_cast<float>(-1e-3));
  EXPECT_EQ(r.arrays.at("PointData/id").type, "Int32");
  EXPECT_EQ(r.arrays.at("PointData/id").values, (std::vector<double>{1600, 1601, 1602}));
  EXPECT_EQ(r.arrays.at("Verts/connectivity").values, (std::vector<double>{0, 1, 2}));
  EXPECT_EQ(r.arrays.at("Verts/offsets").values, (std::vector<double>{1, 2, 3}));
  EXPECT_FALSE(fs::exists(fs::path(f.string() + ".partial")));
}

TEST(VtkXml, AppendedBlockIsAByteCountThenTheValuesAtTheStatedOffset) {
  // Decoded here by hand from the bytes, not with readVtkXml: the first array's offset, its
  // UInt64 byte count and its first Float32.
  const fs::path f = tempPath("layout.vtp");
  writeVtpPoints(f, {{1, 2, 3}, {4, 5, 6}}, {{"radius", {0.5, 0.75}}}, {}, {}, 0.0);
  const std::string s = slurp(f);
  ASSERT_NE(s.find("header_type=\"UInt64\""), std::string::npos);
  ASSERT_NE(
      s.find("<DataArray type=\"Float32\" Name=\"radius\" format=\"appended\" offset=\"0\"/>"),
      std::string::npos);
  const std::size_t under = s.find('_', s.find("<AppendedData encoding=\"raw\">"));
  ASSERT_NE(under, std::string::npos);
  std::uint64_t count = 0;
  std::memcpy(&count, s.data() + under + 1, 8);
  EXPECT_EQ(count, 8u);  // two Float32
  float first = 0;
  std::memcpy(&first, s.data() + under + 9, 4);
  EXPECT_EQ(first, 0.5f);
  // The file ends with the closing tags after the last block.
  EXPECT_EQ(s.substr(s.size() - 11), "</VTKFile>\n");
}

TEST(VtkXml, BoxesAreHexahedraWithCellData) {
  const fs::path f = tempPath("boxes.vtu");
  writeVtuBoxes(f, {{0, 0, 0}, {1, 0, -0.5}}, {{0.5, 0.5, 0.25}, {0.1, 0.2, 0.3}},
                {{"Fz", {10, 20}}, {"uz", {0, -1e-3}}}, 1.0);
  const VtkXmlFile r = readVtkXml(f);
  EXPECT_EQ(r.type, "UnstructuredGrid");
  EXPECT_EQ(r.points, 16);
  EXPECT_EQ(r.cells, 2);
  EXPECT_EQ(r.arrays.at("Cells/types").values, (std::vector<double>{12, 12}));
  EXPECT_EQ(r.arrays.at("Cells/offsets").values, (std::vector<double>{8, 16}));
  EXPECT_EQ(r.arrays.at("CellData/Fz").values, (std::vector<double>{10, 20}));
  const auto& p = r.arrays.at("Points/Points").values;
  // Second box, first corner (-x, -y, -z) and last corner (-x, +y, +z) in VTK hexahedron order.
  EXPECT_EQ(p[3 * 8 + 0], 0.9f);
  EXPECT_EQ(p[3 * 8 + 1], -0.2f);
  EXPECT_EQ(p[3 * 8 + 2], -0.8f);
  EXPECT_EQ(p[3 * 15 + 1], 0.2f);
  EXPECT_EQ(p[3 * 15 + 2], static_cast<float>(-0.2));
}

TEST(VtkXml, MeshHasPolysWithOffsetsOfThree) {
  const fs::path f = tempPath("mesh.vtp");
  writeVtpMesh(f, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{0, 2, 1}, {0, 1, 3}}, 0.5);
  const VtkXmlFile r = readVtkXml(f);
  EXPECT_EQ(r.points, 4);
  EXPECT_EQ(r.cells, 2);
  EXPECT_EQ(r.arrays.at("Polys/connectivity").values, (std::vector<double>{0, 2, 1, 0, 1, 3}));
  EXPECT_EQ(r.arrays.at("Polys/offsets").values, (std::vector<double>{3, 6}));
}

TEST(VtkXml, BadInputIsReportedInFullAndNothingIsWritten) {
  const fs::path f = tempPath("bad.vtp");
  fs::remove(f);
  try {
    writeVtpPoints(f, {{0, 0, 0}}, {{"radius", {1, 2}}, {"a b", {1}}}, {{"radius", {{0, 0, 0}}}},
                   {}, std::numeric_limits<double>::quiet_NaN());
    FAIL();
  } catch (const InputError& e) {
    const auto& p = e.problems();
    EXPECT_EQ(p.size(), 4u) << e.what();  // time, size of radius, whitespace, radius used twice
    for (const auto& m : p) EXPECT_NE(m.find(f.string()), std::string::npos) << m;
  }
  EXPECT_THROW(writeVtuBoxes(f, {{0, 0, 0}}, {{-1, 0, 0}}, {}, 0.0), InputError);
  EXPECT_THROW(writeVtpMesh(f, {{0, 0, 0}}, {{0, 0, 1}}, 0.0), InputError);
  EXPECT_FALSE(fs::exists(f));
}

TEST(VtkXml, CollectionListsEveryFrameWithItsExactTime) {
  const fs::path f = tempPath("series.pvd");
  const std::vector<PvdEntry> in{{0.0, "frames/p_000000.vtp"},
                                 {0.1 + 0.2, "frames/p_000001.vtp"},
                                 {2.0000000000000004, "frames/p_000002.vtp"}};
  writePvd(f, in);
  const auto out = readPvd(f);
  ASSERT_EQ(out.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(out[i].time, in[i].time);  // bit-exact through %.17g
    EXPECT_EQ(out[i].file, in[i].file);
  }
  // Times must increase; nothing is written then.
  const fs::path g = tempPath("unordered.pvd");
  fs::remove(g);
  EXPECT_THROW(writePvd(g, {{1.0, "a.vtp"}, {1.0, "b.vtp"}}), InputError);
  EXPECT_FALSE(fs::exists(g));
}

TEST(VtkXml, TruncatedFileIsAnInputErrorNamingIt) {
  const fs::path f = tempPath("cut.vtp");
  writeVtpPoints(f, std::vector<Vec3>(100, Vec3(1, 2, 3)),
                 {{"radius", std::vector<double>(100, 0.1)}}, {}, {}, 0.0);
  const std::string s = slurp(f);
  {
    std::ofstream out(f, std::ios::binary | std::ios::trunc);
    out << s.substr(0, s.size() - 400);
  }
  try {
    readVtkXml(f);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("beyond the end"), std::string::npos) << e.what();
  }
}
