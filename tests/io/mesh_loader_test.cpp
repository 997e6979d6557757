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
double polygonPolarOverArea(int n, double r) {
  return r * r * (2.0 + std::cos(2.0 * std::numbers::pi / n)) / 6.0;
}

// Axis-aligned box [-h, h], 12 outward triangles (each quad split along a diagonal).
TriangleMesh makeBox(const Vec3& h) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(),
                            (i & 4) ? h.z() : -h.z());
  // Quads counter-clockwise seen from outside: -x, +x, -y, +y, -z, +z.
  const int quads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (const auto& q : quads) {
    m.triangles.push_back({q[0], q[1], q[2]});
    m.triangles.push_back({q[0], q[2], q[3]});
  }
  return m;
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

TEST(MeshMassProperties, PrismMatchesClosedForms) {
  const double rho = 7800.0;
  for (int n : {3, 4, 7, 20}) {
    const double r = 0.15;
    const double t = 0.025;
    const TriangleMesh prism = subgrade::makePrism(n, r, t);
    ASSERT_TRUE(subgrade::checkClosed(prism).empty()) << "n = " << n;
    EXPECT_EQ(prism.vertices.size(), static_cast<std::size_t>(2 * n + 2));
    EXPECT_EQ(prism.triangles.size(), static_cast<std::size_t>(4 * n));

    const auto p = subgrade::computeMassProperties(prism, rho);
    const double volume = polygonArea(n, r) * t;
    const double mass = rho * volume;
    EXPECT_NEAR(p.volume, volume, kRoundoff * volume) << "n = " << n;
    EXPECT_NEAR(p.mass, mass, kRoundoff * mass);
    EXPECT_LT(p.centroid.norm(), kRoundoff * r);
    // About the axis: m * J/A. Across (x and y equal for any regular polygon, n >= 3):
    // m (J/(2A) + t^2/12).
    const double i_axis = mass * polygonPolarOverArea(n, r);
    const double i_across = mass * (0.5 * polygonPolarOverArea(n, r) + t * t / 12.0);
    Mat3 expected = Mat3::Zero();
    expected.diagonal() << i_across, i_across, i_axis;
    EXPECT_LT(maxAbs(p.inertia - expected), kRoundoff * i_axis) << "n = " << n << "\n"
                                                                << p.inertia << "\nexpected\n"
                                                                << expected;
  }
}

TEST(MeshMassProperties, ShiftedRotatedBoxMatchesClosedForm) {
  const Vec3 h(0.3, 0.1, 0.05);  // half extents [m]
  const Vec3 centre(1.5, -2.0, 0.7);
  const Mat3 rot = Eigen::AngleAxisd(0.7, Vec3(1.0, 2.0, -0.5).normalized()).toRotationMatrix();
  TriangleMesh box = makeBox(h);
  for (Vec3& v : box.vertices) v = rot * v + centre;
  ASSERT_TRUE(subgrade::checkClosed(box).empty());

  const double rho = 2650.0;
  const auto p = subgrade::computeMassProperties(box, rho);
  const Vec3 e = 2.0 * h;
  const double volume = e.prod();
  const double mass = rho * volume;
  Mat3 body = Mat3::Zero();
  body.diagonal() << mass * (e.y() * e.y() + e.z() * e.z()) / 12.0,
      mass * (e.x() * e.x() + e.z() * e.z()) / 12.0, mass * (e.x() * e.x() + e.y() * e.y()) / 12.0;
  const Mat3 expected = rot * body * rot.transpose();
  EXPECT_NEAR(p.volume, volume, kRoundoff * volume);
  EXPECT_LT((p.centroid - centre).norm(), kRoundoff * centre.norm());
  EXPECT_LT(maxAbs(p.inertia - expected), kRoundoff * maxAbs(body));
}

TEST(MeshMassProperties, ScalingToPrescribedMassKeepsGeometry) {
  const auto steel = subgrade::computeMassProperties(subgrade::makePrism(20, 0.15, 0.025), 7800.0);
  const auto plate = subgrade::scaledToMass(steel, 10.0);
  EXPECT_DOUBLE_EQ(plate.mass, 10.0);
  EXPECT_DOUBLE_EQ(plate.volume, steel.volume);
  EXPECT_NEAR(plate.density, 10.0 / steel.volume, kRoundoff * plate.density);
  EXPECT_LT(maxAbs(plate.inertia - steel.inertia * (10.0 / steel.mass)),
            kRoundoff * maxAbs(plate.inertia));
  EXPECT_EQ(plate.centroid, steel.centroid);
}

TEST(MeshGeometry, BoundingBoxAndTranslation) {
  const TriangleMesh prism = subgrade::makePrism(20, 0.15, 0.025);
  const auto box = subgrade::boundingBox(prism);
  // Vertex 0 of the ring is on +x, vertex 10 on -x; y reaches r sin(90 deg) at k = 5.
  EXPECT_NEAR(box.min.x(), -0.15, kRoundoff);
  EXPECT_DOUBLE_EQ(box.max.x(), 0.15);
  EXPECT_NEAR(box.max.y(), 0.15, kRoundoff);
  EXPECT_DOUBLE_EQ(box.min.z(), -0.0125);
  EXPECT_DOUBLE_EQ(box.max.z(), 0.0125);
  const auto moved = subgrade::translated(prism, Vec3(1.0, 2.0, 3.0));
  const auto p = subgrade::computeMassProperties(moved, 1.0);
  EXPECT_LT((p.centroid - Vec3(1.0, 2.0, 3.0)).norm(), kRoundoff);
}

TEST(MeshCheckClosed, ReportsHolesFlipsInversionAndDegenerates) {
  const TriangleMesh prism = subgrade::makePrism(6, 1.0, 1.0);

  TriangleMesh holed = prism;
  holed.triangles.pop_back();
  const auto hole = subgrade::checkClosed(holed);
  ASSERT_EQ(hole.size(), 3u);  // the three edges of the missing triangle
  for (const auto& msg : hole) EXPECT_NE(msg.find("only one triangle"), std::string::npos) << msg;

  TriangleMesh flipped = prism;
  std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);
  const auto flip = subgrade::checkClosed(flipped);
  ASSERT_EQ(flip.size(), 3u);
  for (const auto& msg : flip) EXPECT_NE(msg.find("same direction"), std::string::npos) << msg;

  TriangleMesh inverted = prism;
  for (auto& tri : inverted.triangles) std::swap(tri[1], tri[2]);
  const auto inv = subgrade::checkClosed(inverted);
  ASSERT_EQ(inv.size(), 1u);
  EXPECT_NE(inv[0].find("enclosed volume is -"), std::string::npos) << inv[0];

  TriangleMesh degenerate = prism;
  degenerate.triangles.push_back({3, 3, 4});
  const auto deg = subgrade::checkClosed(degenerate);
  ASSERT_FALSE(deg.empty());
  EXPECT_NE(deg[0].find("repeats a vertex"), std::string::npos) << deg[0];

  TriangleMesh bad_index = prism;
  bad_index.triangles[2][1] = 99;
  const auto idx = subgrade::checkClosed(bad_index);
  ASSERT_EQ(idx.size(), 1u);
  EXPECT_NE(idx[0].find("vertex index 99 outside [0, 13]"), std::string::npos) << idx[0];

  EXPECT_EQ(subgrade::checkClosed(TriangleMesh{}),
            std::vector<std::string>{"mesh has no triangles"});
}

TEST(MeshCheckClosed, CapsLongListsWithACount) {
  // Removing every side triangle of a 40-gon prism leaves 80 + 80 open edges... of which the
  // ring edges (80) and the side diagonals/verticals are all open: far more than the cap.
  TriangleMesh prism = subgrade::makePrism(40, 1.0, 1.0);
  std::vector<std::array<int, 3>> caps;
  for (std::size_t t = 0; t < prism.triangles.size(); t += 4) {
    caps.push_back(prism.triangles[t]);
    caps.push_back(prism.triangles[t + 1]);
  }
  prism.triangles = caps;
  const auto problems = subgrade::checkClosed(prism);
  ASSERT_EQ(problems.size(), 11u);  // 10 listed + the summary line
  EXPECT_EQ(problems.back(), "... and 70 more open edges");
}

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
