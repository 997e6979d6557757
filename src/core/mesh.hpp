#pragma once
/// Closed triangle meshes (the steel plate of paper §2.3) and their rigid-body geometry, no Bullet:
/// mass properties by the divergence theorem, closedness checks, bounding box, prism generator.
#include <array>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace subgrade {

/// An indexed triangle mesh; a solid's surface when closed and oriented outward (counter-clockwise
/// seen from outside, right-hand normal pointing out).
struct TriangleMesh {
  std::vector<Vec3> vertices;  ///< vertex positions [m]
  std::vector<std::array<int, 3>>
      triangles;  ///< vertex indices, counter-clockwise seen from outside
};

/// Rigid-body properties of a homogeneous solid bounded by a closed, outward-oriented mesh.
struct MeshMassProperties {
  double volume = 0.0;           ///< enclosed volume [m^3]
  double density = 0.0;          ///< density [kg/m^3]
  double mass = 0.0;             ///< mass = density * volume [kg]
  Vec3 centroid = Vec3::Zero();  ///< centre of mass in mesh coordinates [m]
  Mat3 inertia = Mat3::Zero();   ///< inertia tensor about the centroid, mesh axes [kg m^2]
};

/// Axis-aligned bounding box.
struct Aabb {
  Vec3 min = Vec3::Zero();  ///< lower corner [m]
  Vec3 max = Vec3::Zero();  ///< upper corner [m]
};

/// Volume, centroid and inertia about the centroid of a homogeneous solid of `density` [kg/m^3]
/// bounded by `mesh` (divergence theorem, exact for a closed outward mesh; the result is only
/// meaningful if checkClosed(mesh) is empty). Asserts valid indices and a non-zero volume.
MeshMassProperties computeMassProperties(const TriangleMesh& mesh, double density);

/// The same solid with its mass prescribed to `mass` [kg] (the paper sets the plate to 10 kg):
/// density and inertia scale by mass / old mass, the geometry (volume, centroid) is unchanged.
MeshMassProperties scaledToMass(const MeshMassProperties& props, double mass);

/// Every reason `mesh` is not the closed, outward-oriented surface of a solid (empty: it is one):
/// no triangles, an index out of range, a degenerate triangle, an edge not shared by exactly two
/// triangles of opposite orientation, a non-positive enclosed volume. Lists are capped per kind.
std::vector<std::string> checkClosed(const TriangleMesh& mesh);

/// Bounding box of the vertices [m] (all zero for an empty mesh).
Aabb boundingBox(const TriangleMesh& mesh);

/// A copy of `mesh` with every vertex moved by `offset` [m] (e.g. to put the centroid at the
/// origin).
TriangleMesh translated(const TriangleMesh& mesh, const Vec3& offset);

/// A right prism on a regular polygon with `edges` sides (>= 3) whose vertices lie on the circle of
/// `radius` [m] (circumscribed), first vertex on +x, axis z, spanning z in [-thickness/2,
/// thickness/2] [m]; caps fanned from a centre vertex, outward triangles:
/// 2 * edges + 2 vertices, 4 * edges triangles.
TriangleMesh makePrism(int edges, double radius, double thickness);

}  // namespace subgrade
