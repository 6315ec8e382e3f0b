#pragma once
/// \file mesh_io.hpp
/// Triangle meshes to and from files through assimp (library exo_mesh; assimp is private).
///
/// Units: an exo::TriangleMesh is in metres. STL carries no unit; CAD programs and slicers read
/// it as millimetres, so writeStl scales by `scale` (default 1000: metres → mm). glTF 2 is in
/// metres by specification, so writeGltf writes metres (a `.gltf` JSON file and a `.bin` buffer
/// beside it). Thread contract: free functions; each call uses its own assimp objects.

#include "exo/pulley_train.hpp"

#include <string>

namespace exo {

/// Binary STL, written atomically. Throws InputError when assimp cannot export.
void writeStl(const std::string& path, const TriangleMesh& mesh, const std::string& name,
              double scale = 1000);
/// glTF 2 (JSON + .bin buffer). Throws InputError when assimp cannot export.
void writeGltf(const std::string& path, const TriangleMesh& mesh, const std::string& name);

/// Reads any mesh file assimp understands, all meshes of the scene merged, identical vertices
/// joined (coordinates as stored in the file: mm for our STL, m for glTF). Throws InputError.
TriangleMesh readMesh(const std::string& path);

}  // namespace exo
