#include "io/mesh_loader.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <array>
#include <assimp/Importer.hpp>
#include <map>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace subgrade::io {

namespace {

// Collects the triangles of a scene into one mesh, welding vertices at bit-identical positions.
// assimp's JoinIdenticalVertices compares normals and texture coordinates too, so an STL (face
// normals) or an OBJ with per-face normals keeps one vertex per face corner and every edge looks
// open; welding by position alone restores the topology the closedness check needs. Positions are
// compared exactly: files written for solids repeat each corner's coordinates verbatim.
class MeshMerger {
 public:
  explicit MeshMerger(const aiScene& scene) : m_scene(scene) {}

  void addNode(const aiNode& node, const aiMatrix4x4& parent) {
    const aiMatrix4x4 world = parent * node.mTransformation;
    // A mirroring transform turns outward triangles inward: swap two corners to undo it.
    const bool mirrored = world.Determinant() < 0.0f;
    for (unsigned m = 0; m < node.mNumMeshes; ++m)
      addMesh(*m_scene.mMeshes[node.mMeshes[m]], world, mirrored);
    for (unsigned c = 0; c < node.mNumChildren; ++c) addNode(*node.mChildren[c], world);
  }

  TriangleMesh take() { return std::move(m_mesh); }
  std::size_t nonTriangles() const { return m_non_triangles; }

 private:
  void addMesh(const aiMesh& mesh, const aiMatrix4x4& world, bool mirrored) {
    std::vector<int> index(mesh.mNumVertices);
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = world * mesh.mVertices[v];
      // + 0.0 maps -0.0 to +0.0 so the two zeros weld.
      const std::array<double, 3> key{static_cast<double>(p.x) + 0.0,
                                      static_cast<double>(p.y) + 0.0,
                                      static_cast<double>(p.z) + 0.0};
      auto [it, inserted] = m_index.try_emplace(key, static_cast<int>(m_mesh.vertices.size()));
      if (inserted) m_mesh.vertices.emplace_back(key[0], key[1], key[2]);
      index[v] = it->second;
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) {
        ++m_non_triangles;  // points and lines survive aiProcess_Triangulate
        continue;
      }
      std::array<int, 3> tri{index[face.mIndices[0]], index[face.mIndices[1]],
                             index[face.mIndices[2]]};
      if (mirrored) std::swap(tri[1], tri[2]);
      m_mesh.triangles.push_back(tri);
    }
  }

  const aiScene& m_scene;
  TriangleMesh m_mesh;
  std::map<std::array<double, 3>, int> m_index;
  std::size_t m_non_triangles = 0;
};

}  // namespace

TriangleMesh loadMesh(const std::filesystem::path& path) {
  const std::string where = "mesh file '" + path.string() + "'";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw IoError("cannot read " + where + ": " +
                  (std::filesystem::exists(path, ec) ? "not a regular file" : "no such file"));

  // Only steps that keep the winding: Triangulate fans polygons in their own order,
  // JoinIdenticalVertices merges duplicates. Nothing that flips or fixes normals (e.g.
  // FixInfacingNormals): a wrongly oriented file must be reported, not silently repaired.
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(path.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (scene == nullptr || scene->mRootNode == nullptr)
    throw IoError("cannot read " + where + ": assimp: " + importer.GetErrorString());

  MeshMerger merger(*scene);
  merger.addNode(*scene->mRootNode, aiMatrix4x4());
  const std::size_t non_triangles = merger.nonTriangles();
  TriangleMesh mesh = merger.take();

  Problems problems;
  if (non_triangles > 0)
    problems.add(where + ": " + std::to_string(non_triangles) +
                 " faces are points or lines, a solid's surface has triangles only");
  problems.addAll(checkClosed(mesh), where + ": ");
  problems.throwIfAny();
  return mesh;
}

}  // namespace subgrade::io
