#include "io/mesh_loader.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "core/error.hpp"
#include "core/mesh.hpp"

namespace {

using subgrade::Mat3;
using subgrade::TriangleMesh;
using subgrade::Vec3;
namespace fs = std::filesystem;

// Rounding only: a few hundred floating-point operations on O(1) values, so 1e-12 relative is
// about 1e4 ulp, far above the rounding and far below any modelling error worth catching.
constexpr double kRoundoff = 1e-12;

const fs::path kPlate = fs::path(SUBGRADE_SOURCE_DIR) / "assets" / "plate.obj";

// Regular n-gon of circumradius r: area n r^2 sin(2 pi/n) / 2, polar second moment of area
// A r^2 (2 + cos(2 pi/n)) / 6 (sum over the n centre triangles of A_t (|p1|^2 + |p2|^2 + p1.p2)/6).
double polygonArea(int n, double r) {
  return 0.5 * n * r * r * std::sin(2.0 * std::numbers::pi / n);
}

fs::path writeTemp(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("subgrade_mesh_loader_test_" + name);
  std::ofstream(p) << text;
  return p;
}

// The plate OBJ with every line for which `drop` is true left out.
template <class Drop>
std::string plateText(Drop drop) {
  std::ifstream in(kPlate);
  std::string line;
  std::string out;
  int face = 0;
  while (std::getline(in, line)) {
    const bool is_face = line.rfind("f ", 0) == 0;
    if (!(is_face && drop(face))) out += line + "\n";
    if (is_face) ++face;
  }
  return out;
}

double maxAbs(const Mat3& m) { return m.cwiseAbs().maxCoeff(); }

TEST(MeshLoader, LoadsThePlateAssetAsAClosedTwentySidedPrism) {
  const TriangleMesh plate = subgrade::io::loadMesh(kPlate);
  EXPECT_EQ(plate.vertices.size(), 42u);   // 2 centres + 2 rings of 20
  EXPECT_EQ(plate.triangles.size(), 80u);  // 2 x 20 side + 2 x 20 cap triangles
  EXPECT_TRUE(subgrade::checkClosed(plate).empty());

  // Debian's assimp stores coordinates as float and parses them with its fast_atof, which is
  // not always correctly rounded: a coordinate of size 0.15 m may be off by a couple of float ulps
  // (2^-24 * 0.15 m = 9e-9 m each). Hence 3e-8 m per coordinate and 1e-6 relative on the
  // integrals (each ~ r^2 t or m r^2: three coordinates' worth of 1.2e-7 relative error, doubled).
  constexpr double kFloatCoord = 3e-8;
  constexpr double kFloatRel = 1e-6;
  const TriangleMesh exact = subgrade::makePrism(20, 0.15, 0.025);

  // Vertex for vertex and triangle for triangle (same winding) the file is makePrism's prism.
  std::vector<int> to_exact(plate.vertices.size(), -1);
  std::vector<int> hits(exact.vertices.size(), 0);
  for (std::size_t i = 0; i < plate.vertices.size(); ++i)
    for (std::size_t j = 0; j < exact.vertices.size(); ++j)
      if ((plate.vertices[i] - exact.vertices[j]).cwiseAbs().maxCoeff() < kFloatCoord) {
        to_exact[i] = static_cast<int>(j);
        ++hits[j];
      }
  for (std::size_t j = 0; j < hits.size(); ++j) ASSERT_EQ(hits[j], 1) << "prism vertex " << j;
  const auto canonical = [](std::array<int, 3> t) {  // rotate the smallest index first
    while (t[0] != std::min({t[0], t[1], t[2]})) t = {t[1], t[2], t[0]};
    return t;
  };
  std::vector<std::array<int, 3>> mapped, expected;
  for (const auto& t : plate.triangles)
    mapped.push_back(canonical({to_exact[t[0]], to_exact[t[1]], to_exact[t[2]]}));
  for (const auto& t : exact.triangles) expected.push_back(canonical(t));
  std::sort(mapped.begin(), mapped.end());
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(mapped, expected);

  const auto p = subgrade::computeMassProperties(plate, 7800.0);
  const auto q = subgrade::computeMassProperties(exact, 7800.0);
  const double volume = polygonArea(20, 0.15) * 0.025;
  EXPECT_NEAR(p.volume, volume, kFloatRel * volume);
  EXPECT_LT(p.centroid.norm(), kFloatCoord);
  EXPECT_LT(maxAbs(p.inertia - q.inertia), kFloatRel * maxAbs(q.inertia));
  const auto box = subgrade::boundingBox(plate);
  EXPECT_NEAR(box.max.z() - box.min.z(), 0.025, 2 * kFloatCoord);
  EXPECT_NEAR(box.max.x() - box.min.x(), 0.30, 2 * kFloatCoord);
}

TEST(MeshLoader, TriangulatesQuadsAndKeepsTheirWinding) {
  // Unit cube written as six outward quads.
  const fs::path p = writeTemp("cube.obj",
                               "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 0 0 1\nv 1 0 1\nv 0 1 1\n"
                               "v 1 1 1\nf 1 5 7 3\nf 2 4 8 6\nf 1 2 6 5\nf 3 7 8 4\nf 1 3 4 2\n"
                               "f 5 6 8 7\n");
  const TriangleMesh cube = subgrade::io::loadMesh(p);
  EXPECT_EQ(cube.triangles.size(), 12u);
  const auto props = subgrade::computeMassProperties(cube, 1.0);
  EXPECT_NEAR(props.volume, 1.0, kRoundoff);  // positive: the winding survived triangulation
  EXPECT_LT((props.centroid - Vec3(0.5, 0.5, 0.5)).norm(), kRoundoff);
  fs::remove(p);
}

TEST(MeshLoader, WeldsTheSeparateCornersOfAnStl) {
  // ASCII STL repeats every corner per facet (with a facet normal); the loader must weld them.
  const std::string v0 = "0 0 0", v1 = "1 0 0", v2 = "0 1 0", v3 = "0 0 1";
  const auto facet = [](const std::string& a, const std::string& b, const std::string& c) {
    return "facet normal 0 0 0\nouter loop\nvertex " + a + "\nvertex " + b + "\nvertex " + c +
           "\nendloop\nendfacet\n";
  };
  const fs::path p =
      writeTemp("tetra.stl", "solid tetra\n" + facet(v0, v2, v1) + facet(v0, v1, v3) +
                                 facet(v0, v3, v2) + facet(v1, v2, v3) + "endsolid tetra\n");
  const TriangleMesh tetra = subgrade::io::loadMesh(p);
  EXPECT_EQ(tetra.vertices.size(), 4u);
  EXPECT_NEAR(subgrade::computeMassProperties(tetra, 1.0).volume, 1.0 / 6.0, kRoundoff);
  fs::remove(p);
}

TEST(MeshLoader, MissingFileIsAnIoErrorNamingThePath) {
  const fs::path p = fs::temp_directory_path() / "subgrade_no_such_plate.obj";
  try {
    subgrade::io::loadMesh(p);
    FAIL() << "no exception";
  } catch (const subgrade::IoError& e) {
    EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no such file"), std::string::npos) << e.what();
  }
}

TEST(MeshLoader, GarbageFileIsAnIoErrorWithAssimpsMessage) {
  const fs::path p = writeTemp("garbage.stl", std::string("\x01\x02garbage\xff\xfe", 12));
  try {
    subgrade::io::loadMesh(p);
    FAIL() << "no exception";
  } catch (const subgrade::IoError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(p.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find("assimp: "), std::string::npos) << msg;
    EXPECT_GT(msg.size(), msg.find("assimp: ") + 8) << "assimp's own error text is missing";
  }
  fs::remove(p);
}

TEST(MeshLoader, PlateWithAMissingFaceIsAnInputErrorListingTheOpenEdges) {
  const fs::path p = writeTemp("holed_plate.obj", plateText([](int face) { return face == 7; }));
  try {
    subgrade::io::loadMesh(p);
    FAIL() << "no exception";
  } catch (const subgrade::InputError& e) {
    ASSERT_EQ(e.problems().size(), 3u) << e.what();
    for (const auto& msg : e.problems()) {
      EXPECT_EQ(msg.rfind("mesh file '" + p.string() + "': edge (", 0), 0u) << msg;
      EXPECT_NE(msg.find("only one triangle"), std::string::npos) << msg;
    }
  }
  fs::remove(p);
}

TEST(MeshLoader, FileWithoutTrianglesIsAnInputError) {
  const fs::path p = writeTemp("empty.obj", "# only a comment\nv 0 0 0\nv 1 0 0\n");
  EXPECT_THROW(subgrade::io::loadMesh(p), subgrade::InputError);
  fs::remove(p);
}

}  // namespace
