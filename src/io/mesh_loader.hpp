#pragma once
/// Loading closed triangle meshes (the plate of paper §2.3) from OBJ, STL, PLY, ... with assimp.
/// The assimp headers stay inside mesh_loader.cpp.
#include <filesystem>

#include "core/mesh.hpp"

namespace subgrade::io {

/// Reads every mesh of the file at `path` (coordinates in metres, as stored; node transforms of the
/// file applied), triangulates polygons, welds vertices at identical positions and checks the
/// result is a closed, outward-oriented surface (subgrade::checkClosed).
/// Throws IoError when the file is missing or assimp cannot read it (message: path and assimp's
/// error); InputError when it holds no triangles, primitives other than triangles (points, lines)
/// or is not closed (one problem per line, prefixed by the path).
TriangleMesh loadMesh(const std::filesystem::path& path);

}  // namespace subgrade::io
