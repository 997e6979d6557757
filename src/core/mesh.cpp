#include "core/mesh.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <unordered_map>

#include "core/error.hpp"

namespace subgrade {

namespace {

// Messages of one kind beyond this many are summarised in one line: a broken STL can have
// thousands of open edges and the user needs the first few and the count, not a wall of text.
constexpr std::size_t kMaxListed = 10;

class CappedList {
 public:
  explicit CappedList(std::string what) : m_what(std::move(what)) {}
  void add(std::string msg) {
    if (m_items.size() < kMaxListed) m_items.push_back(std::move(msg));
    ++m_total;
  }
  void appendTo(std::vector<std::string>& out) const {
    out.insert(out.end(), m_items.begin(), m_items.end());
    if (m_total > m_items.size())
      out.push_back("... and " + std::to_string(m_total - m_items.size()) + " more " + m_what);
  }

 private:
  std::string m_what;
  std::vector<std::string> m_items;
  std::size_t m_total = 0;
};

std::string triangleText(const TriangleMesh& mesh, std::size_t t) {
  const auto& tri = mesh.triangles[t];
  return "triangle " + std::to_string(t) + " (vertices " + std::to_string(tri[0]) + " " +
         std::to_string(tri[1]) + " " + std::to_string(tri[2]) + ")";
}

// Six times the signed volume enclosed by the triangles, measured from `ref` (the divergence
// theorem: sum of signed tetrahedra ref-a-b-c). Subtracting a point near the mesh (the bounding-box
// centre) keeps the cancellation small for meshes far from the origin.
double sixSignedVolume(const TriangleMesh& mesh, const Vec3& ref) {
  double six_v = 0.0;
  for (const auto& tri : mesh.triangles) {
    const Vec3 a = mesh.vertices[tri[0]] - ref;
    const Vec3 b = mesh.vertices[tri[1]] - ref;
    const Vec3 c = mesh.vertices[tri[2]] - ref;
    six_v += a.dot(b.cross(c));
  }
  return six_v;
}

// Built by append: GCC 12 warns falsely (-Wrestrict) on "(" + std::string.
std::string pointText(const Vec3& v) {
  std::string s = "(";
  s += formatValue(v.x());
  s += ", ";
  s += formatValue(v.y());
  s += ", ";
  s += formatValue(v.z());
  s += ')';
  return s;
}

Vec3 boxCentre(const TriangleMesh& mesh) {
  const Aabb box = boundingBox(mesh);
  return 0.5 * (box.min + box.max);
}

}  // namespace

Aabb boundingBox(const TriangleMesh& mesh) {
  Aabb box;
  if (mesh.vertices.empty()) return box;
  box.min = box.max = mesh.vertices.front();
  for (const Vec3& v : mesh.vertices) {
    box.min = box.min.cwiseMin(v);
    box.max = box.max.cwiseMax(v);
  }
  return box;
}

TriangleMesh translated(const TriangleMesh& mesh, const Vec3& offset) {
  TriangleMesh out = mesh;
  for (Vec3& v : out.vertices) v += offset;
  return out;
}

MeshMassProperties computeMassProperties(const TriangleMesh& mesh, double density) {
  const int n_vertices = static_cast<int>(mesh.vertices.size());
  for (const auto& tri : mesh.triangles)
    for (int i : tri)
      SUBGRADE_ASSERT(i >= 0 && i < n_vertices, "computeMassProperties: vertex index out of range");

  // Divergence theorem, done as a sum of signed tetrahedra (ref, a, b, c) with a, b, c relative to
  // ref: volume det/6, first moment V (a+b+c)/4, second moment
  // int x x^T dV = V/20 (a a^T + b b^T + c c^T + s s^T) with s = a + b + c (exact for a tetrahedron
  // with one vertex at ref). Outward triangles give positive tetrahedra for a convex solid; the
  // negative ones of a concave solid cancel exactly the parts outside.
  const Vec3 ref = boxCentre(mesh);
  double volume = 0.0;
  Vec3 first = Vec3::Zero();
  Mat3 second = Mat3::Zero();
  for (const auto& tri : mesh.triangles) {
    const Vec3 a = mesh.vertices[tri[0]] - ref;
    const Vec3 b = mesh.vertices[tri[1]] - ref;
    const Vec3 c = mesh.vertices[tri[2]] - ref;
    const double v = a.dot(b.cross(c)) / 6.0;
    const Vec3 s = a + b + c;
    volume += v;
    first += v * s / 4.0;
    second += (v / 20.0) *
              (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  SUBGRADE_ASSERT(volume != 0.0, "computeMassProperties: mesh encloses no volume");

  MeshMassProperties p;
  p.volume = volume;
  p.density = density;
  p.mass = density * volume;
  const Vec3 c_rel = first / volume;
  p.centroid = ref + c_rel;
  // Parallel-axis shift of the second moment from ref to the centroid, then I = tr(C) 1 - C.
  const Mat3 c_centroid = second - volume * (c_rel * c_rel.transpose());
  p.inertia = density * (c_centroid.trace() * Mat3::Identity() - c_centroid);
  // Symmetric by construction up to rounding; make it exactly so for downstream eigen-solvers.
  p.inertia = 0.5 * (p.inertia + p.inertia.transpose()).eval();
  return p;
}

MeshMassProperties scaledToMass(const MeshMassProperties& props, double mass) {
  SUBGRADE_ASSERT(props.mass > 0.0, "scaledToMass: original mass must be positive");
  SUBGRADE_ASSERT(mass > 0.0, "scaledToMass: prescribed mass must be positive");
  // Same geometry, uniform density mass/volume: every mass integral scales by the same factor.
  const double factor = mass / props.mass;
  MeshMassProperties p = props;
  p.mass = mass;
  p.density = props.density * factor;
  p.inertia = props.inertia * factor;
  return p;
}

std::vector<std::string> checkClosed(const TriangleMesh& mesh) {
  std::vector<std::string> problems;
  if (mesh.triangles.empty()) {
    problems.push_back("mesh has no triangles");
    return problems;
  }
  const int n_vertices = static_cast<int>(mesh.vertices.size());

  CappedList bad_vertices("non-finite vertices");
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    if (!mesh.vertices[i].allFinite())
      bad_vertices.add("vertex " + std::to_string(i) + " has a non-finite coordinate");
  CappedList bad_indices("triangles with an index out of range");
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int i : mesh.triangles[t])
      if (i < 0 || i >= n_vertices) {
        bad_indices.add(triangleText(mesh, t) + " has vertex index " + std::to_string(i) +
                        " outside [0, " + std::to_string(n_vertices - 1) + "]");
        break;
      }
  bad_vertices.appendTo(problems);
  bad_indices.appendTo(problems);
  if (!problems.empty()) return problems;  // the geometry below would read garbage

  // Degenerate: a repeated index, or an area negligible against the mesh size (relative 1e-12 of
  // the squared bounding-box diagonal: far below any modelling precision, far above rounding).
  const Aabb box = boundingBox(mesh);
  const double diag = (box.max - box.min).norm();
  CappedList degenerate("degenerate triangles");
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) {
      degenerate.add(triangleText(mesh, t) + " repeats a vertex");
      continue;
    }
    const Vec3& a = mesh.vertices[tri[0]];
    const double twice_area = (mesh.vertices[tri[1]] - a).cross(mesh.vertices[tri[2]] - a).norm();
    if (twice_area <= 1e-12 * diag * diag) degenerate.add(triangleText(mesh, t) + " has zero area");
  }

  // Edges: each undirected edge must be used exactly once in each direction (two triangles that
  // agree on orientation traverse their shared edge in opposite directions).
  struct EdgeUse {
    int forward = 0;   // traversed low -> high index
    int backward = 0;  // traversed high -> low index
  };
  std::unordered_map<std::uint64_t, EdgeUse> edges;
  edges.reserve(3 * mesh.triangles.size());
  for (const auto& tri : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      const int a = tri[k];
      const int b = tri[(k + 1) % 3];
      if (a == b) continue;  // already reported as degenerate
      const auto lo = static_cast<std::uint64_t>(std::min(a, b));
      const auto hi = static_cast<std::uint64_t>(std::max(a, b));
      EdgeUse& use = edges[(lo << 32) | hi];
      (a < b ? use.forward : use.backward) += 1;
    }
  }
  std::vector<std::pair<std::uint64_t, EdgeUse>> bad_edges;
  for (const auto& [key, use] : edges)
    if (use.forward != 1 || use.backward != 1) bad_edges.emplace_back(key, use);
  std::sort(bad_edges.begin(), bad_edges.end(),
            [](const auto& x, const auto& y) { return x.first < y.first; });
  CappedList open("open edges");
  CappedList non_manifold("non-manifold edges");
  CappedList flipped("inconsistently oriented edges");
  for (const auto& [key, use] : bad_edges) {
    const auto a = static_cast<std::size_t>(key >> 32);
    const auto b = static_cast<std::size_t>(key & 0xffffffffu);
    const std::string edge = "edge (" + std::to_string(a) + ", " + std::to_string(b) + ") from " +
                             pointText(mesh.vertices[a]) + " to " + pointText(mesh.vertices[b]);
    const int total = use.forward + use.backward;
    if (total == 1)
      open.add(edge + " belongs to only one triangle (hole or open boundary)");
    else if (total > 2)
      non_manifold.add(edge + " is shared by " + std::to_string(total) +
                       " triangles (non-manifold)");
    else
      flipped.add(edge +
                  " is traversed twice in the same direction (neighbouring triangles "
                  "have opposite orientation)");
  }
  degenerate.appendTo(problems);
  open.appendTo(problems);
  non_manifold.appendTo(problems);
  flipped.appendTo(problems);

  // Only a closed, consistently oriented surface has a meaningful signed volume.
  if (bad_edges.empty()) {
    const double volume = sixSignedVolume(mesh, 0.5 * (box.min + box.max)) / 6.0;
    // Relative threshold as for the areas, on the cubed diagonal.
    if (volume <= 1e-12 * diag * diag * diag)
      problems.push_back("enclosed volume is " + formatValue(volume) +
                         " m^3, must be positive (triangles oriented inward, or a flat mesh)");
  }
  return problems;
}

TriangleMesh makePrism(int edges, double radius, double thickness) {
  SUBGRADE_ASSERT(edges >= 3, "makePrism: a prism needs at least 3 edges around");
  SUBGRADE_ASSERT(radius > 0.0 && thickness > 0.0, "makePrism: radius and thickness must be > 0");
  TriangleMesh m;
  const double half = 0.5 * thickness;
  // Vertices: 0 bottom centre, 1 top centre, then bottom ring 2..n+1, top ring n+2..2n+1.
  m.vertices.emplace_back(0.0, 0.0, -half);
  m.vertices.emplace_back(0.0, 0.0, half);
  for (double z : {-half, half})
    for (int k = 0; k < edges; ++k) {
      const double phi = 2.0 * std::numbers::pi * k / edges;
      m.vertices.emplace_back(radius * std::cos(phi), radius * std::sin(phi), z);
    }
  const auto bottom = [edges](int k) { return 2 + (k % edges); };
  const auto top = [edges](int k) { return 2 + edges + (k % edges); };
  for (int k = 0; k < edges; ++k) {
    // Ring runs counter-clockwise seen from +z: the top cap keeps that order, the bottom reverses.
    m.triangles.push_back({1, top(k), top(k + 1)});
    m.triangles.push_back({0, bottom(k + 1), bottom(k)});
    // Side quad (bottom k, bottom k+1, top k+1, top k), outward normal radial.
    m.triangles.push_back({bottom(k), bottom(k + 1), top(k + 1)});
    m.triangles.push_back({bottom(k), top(k + 1), top(k)});
  }
  return m;
}

}  // namespace subgrade
