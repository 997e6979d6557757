#include "core/mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "core/error.hpp"

namespace {

using subgrade::Mat3;
using subgrade::TriangleMesh;
using subgrade::Vec3;

// Rounding only: a few hundred floating-point operations on O(1) values, so 1e-12 relative is
// about 1e4 ulp, far above the rounding and far below any modelling error worth catching.
constexpr double kRoundoff = 1e-12;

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

}  // namespace
