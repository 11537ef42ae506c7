#include "scenes/mesh/scene_file.h"

#include <unistd.h>

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/version.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>

#include <nlohmann/json.hpp>

#include "scenes/layout/file_io.h"
#include "scenes/layout/layout_json.h"
#include "core/error.h"

namespace zsn::scenes {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

// plan (x, y, z) <-> glTF (x, z, -y)
aiVector3D ToGltf(const Eigen::Vector3f& p) { return aiVector3D(p.x(), p.z(), -p.y()); }
Eigen::Vector3f FromGltf(const aiVector3D& v) { return Eigen::Vector3f(v.x, -v.z, v.y); }

std::unique_ptr<aiScene> MakeAiScene(const HouseMesh& mesh) {
  auto scene = std::make_unique<aiScene>();
  const unsigned n = static_cast<unsigned>(mesh.parts.size());
  scene->mRootNode = new aiNode("house");
  scene->mMeshes = new aiMesh*[n];
  scene->mNumMeshes = n;
  scene->mMaterials = new aiMaterial*[n];
  scene->mNumMaterials = n;
  scene->mRootNode->mChildren = new aiNode*[n];
  scene->mRootNode->mNumChildren = n;
  for (unsigned i = 0; i < n; ++i) {
    const MeshPart& part = mesh.parts[i];
    auto* material = new aiMaterial();
    const aiColor4D colour(part.colour.x(), part.colour.y(), part.colour.z(), 1.0f);
    material->AddProperty(&colour, 1, AI_MATKEY_COLOR_DIFFUSE);
    material->AddProperty(&colour, 1, AI_MATKEY_BASE_COLOR);
    const aiString mname(part.name);
    material->AddProperty(&mname, AI_MATKEY_NAME);
    scene->mMaterials[i] = material;

    auto* m = new aiMesh();
    m->mName = aiString(part.name);
    m->mMaterialIndex = i;
    m->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
    m->mNumVertices = static_cast<unsigned>(part.vertices.size());
    m->mVertices = new aiVector3D[m->mNumVertices];
    m->mNormals = new aiVector3D[m->mNumVertices];
    for (unsigned v = 0; v < m->mNumVertices; ++v) {
      m->mVertices[v] = ToGltf(part.vertices[v]);
      m->mNormals[v] = ToGltf(part.normals[v]);
    }
    m->mNumFaces = static_cast<unsigned>(part.indices.size() / 3);
    m->mFaces = new aiFace[m->mNumFaces];
    for (unsigned f = 0; f < m->mNumFaces; ++f) {
      aiFace& face = m->mFaces[f];
      face.mNumIndices = 3;
      face.mIndices = new unsigned[3]{part.indices[3 * f], part.indices[3 * f + 1], part.indices[3 * f + 2]};
    }
    scene->mMeshes[i] = m;

    auto* node = new aiNode(part.name);
    node->mParent = scene->mRootNode;
    node->mMeshes = new unsigned[1]{i};
    node->mNumMeshes = 1;
    scene->mRootNode->mChildren[i] = node;
  }
  return scene;
}

json NodeJson(const MeshPart& part, const Layout& layout) {
  json j = {{"name", part.name}, {"kind", std::string(MeshKindName(part.kind))}, {"room", part.room},
            {"instance_id", part.instance_id}, {"vertices", part.vertices.size()}, {"triangles", part.triangles()}};
  if (part.kind == MeshKind::kObject) {
    for (const ObjectInstance& o : layout.objects) {
      if (o.id == part.instance_id) j["category"] = std::string(api::ObjectCategoryName(o.category));
    }
  }
  return j;
}

MeshKind KindFromName(const std::string& name, const std::string& where) {
  for (MeshKind k : {MeshKind::kFloor, MeshKind::kCeiling, MeshKind::kWall, MeshKind::kObject}) {
    if (name == MeshKindName(k)) return k;
  }
  throw FormatError(where + ": unknown node kind '" + name + "' (wanted floor, ceiling, wall or object)");
}

void CollectNodes(const aiNode* node, std::map<std::string, const aiNode*>& out) {
  out[node->mName.C_Str()] = node;
  for (unsigned i = 0; i < node->mNumChildren; ++i) CollectNodes(node->mChildren[i], out);
}

}  // namespace

std::string ExportScene(const std::string& stem, const Layout& layout, const HouseMesh& mesh) {
  const fs::path base(stem);
  if (base.has_parent_path()) fs::create_directories(base.parent_path());
  const std::string glb = stem + ".glb";
  const std::string sidecar = stem + ".scene.json";
  const std::string tmp = glb + ".tmp." + std::to_string(::getpid());

  const std::unique_ptr<aiScene> scene = MakeAiScene(mesh);
  Assimp::Exporter exporter;
  if (exporter.Export(scene.get(), "glb2", tmp) != AI_SUCCESS) {
    std::remove(tmp.c_str());
    throw IoError(glb + ": assimp could not export: " + exporter.GetErrorString());
  }
  std::error_code ec;
  fs::rename(tmp, glb, ec);
  if (ec) throw IoError(glb + ": cannot rename into place: " + ec.message());

  Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e30f), hi = Eigen::Vector3f::Constant(-1e30f);
  json nodes = json::array();
  for (const MeshPart& part : mesh.parts) {
    for (const auto& v : part.vertices) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    nodes.push_back(NodeJson(part, layout));
  }
  const json root = {{"format", kSceneFormat},
                     {"version", kSceneVersion},
                     {"mesh", fs::path(glb).filename().string()},
                     {"up", "y"},
                     {"bounds", {{"min", {lo.x(), lo.y(), lo.z()}}, {"max", {hi.x(), hi.y(), hi.z()}}}},
                     {"counts", {{"nodes", mesh.parts.size()}, {"vertices", mesh.vertices()}, {"triangles", mesh.triangles()}}},
                     {"nodes", nodes},
                     {"layout", LayoutToJson(layout)}};
  WriteFileAtomic(sidecar, root.dump(1) + "\n");
  return sidecar;
}

SceneFile LoadScene(const std::string& sidecar_path) {
  json root;
  try {
    root = json::parse(ReadFile(sidecar_path));
  } catch (const json::exception& e) {
    throw FormatError(sidecar_path + ": not valid JSON: " + e.what());
  }
  auto need = [&](const char* key) -> const json& {
    if (!root.is_object() || !root.contains(key)) throw FormatError(sidecar_path + ": missing key '" + key + "'");
    return root[key];
  };
  if (need("format") != kSceneFormat) throw FormatError(sidecar_path + ": format: expected \"" + kSceneFormat + "\"");
  if (need("version") != kSceneVersion) throw FormatError(sidecar_path + ": version: unsupported");
  SceneFile scene;
  scene.layout = LayoutFromJson(need("layout"), sidecar_path + " (layout)");
  auto text = [&](const char* key) {
    const json& v = need(key);
    if (!v.is_string()) throw FormatError(sidecar_path + ": " + key + ": expected a string");
    return v.get<std::string>();
  };
  const std::string up = text("up");
  if (up != "y" && up != "z") throw FormatError(sidecar_path + ": up: expected \"y\" or \"z\"");
  const std::string mesh_name = text("mesh");
  api::CheckInsidePath(mesh_name, sidecar_path + ": mesh");
  const json& nodes = need("nodes");
  if (!nodes.is_array()) throw FormatError(sidecar_path + ": nodes: expected an array");

  const fs::path mesh_path = fs::path(sidecar_path).parent_path() / mesh_name;
  if (!fs::exists(mesh_path)) throw IoError(sidecar_path + ": mesh " + mesh_path.string() + " does not exist");
  Assimp::Importer importer;
  const aiScene* ai = importer.ReadFile(mesh_path.string(), aiProcess_Triangulate | aiProcess_GenSmoothNormals);
  if (!ai || !ai->mRootNode) {
    throw FormatError(mesh_path.string() + ": assimp could not read it: " + importer.GetErrorString());
  }
  std::map<std::string, const aiNode*> by_name;
  CollectNodes(ai->mRootNode, by_name);

  for (size_t i = 0; i < nodes.size(); ++i) {
    const json& n = nodes[i];
    const std::string where = sidecar_path + ": nodes[" + std::to_string(i) + "]";
    SceneNode node;
    try {
      node.name = n.at("name").get<std::string>();
      node.kind = KindFromName(n.at("kind").get<std::string>(), where);
      node.room = n.at("room").get<int>();
      node.instance_id = n.at("instance_id").get<int>();
      node.vertices = n.at("vertices").get<size_t>();
      node.triangles = n.at("triangles").get<size_t>();
      if (n.contains("category")) node.category = n["category"].get<std::string>();
    } catch (const json::exception& e) {
      throw FormatError(where + ": " + e.what());
    }
    auto it = by_name.find(node.name);
    if (it == by_name.end()) throw FormatError(where + ": the mesh has no node named '" + node.name + "'");
    MeshPart part;
    part.name = node.name;
    part.kind = node.kind;
    part.room = node.room;
    part.instance_id = node.instance_id;
    const aiNode* an = it->second;
    for (unsigned k = 0; k < an->mNumMeshes; ++k) {
      if (an->mMeshes[k] >= ai->mNumMeshes) throw FormatError(mesh_path.string() + ": node '" + node.name + "' names a mesh it does not have");
      const aiMesh* m = ai->mMeshes[an->mMeshes[k]];
      const uint32_t base = static_cast<uint32_t>(part.vertices.size());
      for (unsigned v = 0; v < m->mNumVertices; ++v) {
        const aiVector3D& p = m->mVertices[v];
        part.vertices.push_back(up == "y" ? FromGltf(p) : Eigen::Vector3f(p.x, p.y, p.z));
        const aiVector3D nn = m->mNormals ? m->mNormals[v] : aiVector3D(0, 0, 1);
        part.normals.push_back(up == "y" ? FromGltf(nn) : Eigen::Vector3f(nn.x, nn.y, nn.z));
      }
      for (unsigned f = 0; f < m->mNumFaces; ++f) {
        if (m->mFaces[f].mNumIndices != 3) continue;
        for (int c = 0; c < 3; ++c) {
          const unsigned index = m->mFaces[f].mIndices[c];
          if (index >= m->mNumVertices) {
            throw FormatError(mesh_path.string() + ": node '" + node.name + "': face " + std::to_string(f) +
                              " names vertex " + std::to_string(index) + " of " + std::to_string(m->mNumVertices));
          }
          part.indices.push_back(base + index);
        }
      }
      aiColor4D colour;
      if (m->mMaterialIndex < ai->mNumMaterials &&
          (ai->mMaterials[m->mMaterialIndex]->Get(AI_MATKEY_BASE_COLOR, colour) == AI_SUCCESS ||
           ai->mMaterials[m->mMaterialIndex]->Get(AI_MATKEY_COLOR_DIFFUSE, colour) == AI_SUCCESS)) {
        part.colour = Eigen::Vector3f(colour.r, colour.g, colour.b);
      }
    }
    if (part.triangles() != node.triangles) {
      throw FormatError(where + ": node '" + node.name + "' has " + std::to_string(part.triangles()) +
                        " triangles in the mesh but the sidecar says " + std::to_string(node.triangles));
    }
    scene.nodes.push_back(node);
    scene.mesh.parts.push_back(std::move(part));
  }
  if (!scene.mesh.parts.empty()) {
    scene.bounds_min = scene.bounds_max = scene.mesh.parts[0].vertices.empty() ? Vec3::Zero()
                                                                                : Vec3(scene.mesh.parts[0].vertices[0].cast<double>());
    for (const MeshPart& p : scene.mesh.parts) {
      for (const auto& v : p.vertices) {
        scene.bounds_min = scene.bounds_min.cwiseMin(v.cast<double>());
        scene.bounds_max = scene.bounds_max.cwiseMax(v.cast<double>());
      }
    }
  }
  return scene;
}

std::string AssimpVersion() {
  return std::to_string(aiGetVersionMajor()) + "." + std::to_string(aiGetVersionMinor()) + "." +
         std::to_string(aiGetVersionPatch());
}

}  // namespace zsn::scenes
