// STL / glTF 2 export and mesh import through assimp (exo/mesh_io.hpp).
#include "exo/mesh_io.hpp"

#include "exo/error.hpp"
#include "exo/pulley.hpp"

#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>

#include <memory>
#include <string>

namespace exo {
namespace {

/// A one-mesh, one-material scene owning its arrays (aiScene's destructor frees them).
std::unique_ptr<aiScene> makeScene(const TriangleMesh& m, const std::string& name, double scale) {
  auto scene = std::make_unique<aiScene>();
  scene->mRootNode = new aiNode();
  scene->mRootNode->mName = aiString(name);
  scene->mMaterials = new aiMaterial*[1];
  scene->mMaterials[0] = new aiMaterial();
  scene->mNumMaterials = 1;
  aiString matName("pulley");
  scene->mMaterials[0]->AddProperty(&matName, AI_MATKEY_NAME);
  scene->mMeshes = new aiMesh*[1];
  scene->mNumMeshes = 1;
  auto* mesh = new aiMesh();
  scene->mMeshes[0] = mesh;
  mesh->mName = aiString(name);
  mesh->mMaterialIndex = 0;
  mesh->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  mesh->mNumVertices = static_cast<unsigned>(m.vertices.size());
  mesh->mVertices = new aiVector3D[m.vertices.size()];
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    const Eigen::Vector3d v = m.vertices[i] * scale;
    mesh->mVertices[i] = aiVector3D(static_cast<ai_real>(v.x()), static_cast<ai_real>(v.y()),
                                    static_cast<ai_real>(v.z()));
  }
  mesh->mNumFaces = static_cast<unsigned>(m.triangles.size());
  mesh->mFaces = new aiFace[m.triangles.size()];
  for (std::size_t f = 0; f < m.triangles.size(); ++f) {
    aiFace& face = mesh->mFaces[f];
    face.mNumIndices = 3;
    face.mIndices = new unsigned[3];
    for (int c = 0; c < 3; ++c) face.mIndices[c] = static_cast<unsigned>(m.triangles[f][c]);
  }
  scene->mRootNode->mMeshes = new unsigned[1]{0};
  scene->mRootNode->mNumMeshes = 1;
  return scene;
}

void collect(const aiScene* s, const aiNode* node, const aiMatrix4x4& parent, TriangleMesh& out) {
  const aiMatrix4x4 T = parent * node->mTransformation;
  for (unsigned i = 0; i < node->mNumMeshes; ++i) {
    const aiMesh* m = s->mMeshes[node->mMeshes[i]];
    const int base = static_cast<int>(out.vertices.size());
    for (unsigned v = 0; v < m->mNumVertices; ++v) {
      const aiVector3D p = T * m->mVertices[v];
      out.vertices.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < m->mNumFaces; ++f) {
      const aiFace& face = m->mFaces[f];
      if (face.mNumIndices != 3) continue;
      out.triangles.push_back({base + static_cast<int>(face.mIndices[0]),
                               base + static_cast<int>(face.mIndices[1]),
                               base + static_cast<int>(face.mIndices[2])});
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) collect(s, node->mChildren[c], T, out);
}

}  // namespace

void writeStl(const std::string& path, const TriangleMesh& mesh, const std::string& name,
              double scale) {
  const auto scene = makeScene(mesh, name, scale);
  Assimp::Exporter ex;
  const aiExportDataBlob* blob = ex.ExportToBlob(scene.get(), "stlb");
  if (!blob)
    throw InputError({path, -1, -1, -1, ""},
                     std::string("STL export failed: ") + ex.GetErrorString());
  writeFileAtomically(path, std::string(static_cast<const char*>(blob->data), blob->size));
}

void writeGltf(const std::string& path, const TriangleMesh& mesh, const std::string& name) {
  const auto scene = makeScene(mesh, name, 1.0);
  Assimp::Exporter ex;
  if (ex.Export(scene.get(), "gltf2", path) != aiReturn_SUCCESS)
    throw InputError({path, -1, -1, -1, ""},
                     std::string("glTF export failed: ") + ex.GetErrorString());
}

TriangleMesh readMesh(const std::string& path) {
  Assimp::Importer im;
  const aiScene* s = im.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (!s || !s->mRootNode)
    throw InputError({path, -1, -1, -1, ""},
                     std::string("cannot read the mesh: ") + im.GetErrorString());
  TriangleMesh out;
  collect(s, s->mRootNode, aiMatrix4x4(), out);
  if (out.triangles.empty()) throw InputError({path, -1, -1, -1, ""}, "the mesh has no triangle");
  return out;
}

}  // namespace exo
