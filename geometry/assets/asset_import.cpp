#include "geometry/assets/asset_import.h"

#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <OpenMesh/Core/System/omstream.hh>
#include <algorithm>
#include <array>
#include <assimp/Importer.hpp>
#include <cctype>
#include <filesystem>
#include <map>

#include "geometry/assets/texture_atlas.h"
#include "geometry/error.h"

namespace meshinv {
namespace {

namespace fs = std::filesystem;

// What one material contributes: its texture or colour, and the faces (corner positions and
// UVs) that use it.
struct MaterialFaces {
  AtlasPart part;
  std::vector<Eigen::Vector3f> corners;  // 3 per face
  bool uvs_missing = false;              // some of its faces have no UVs
};

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// The texture file a material names, resolved beside the asset: Windows separators and "./"
// prefixes are common (the MS3D jeep names ".\jeep1.jpg"), and so is a wrong letter case.
std::string resolve_texture(const fs::path& folder, std::string name) {
  std::replace(name.begin(), name.end(), '\\', '/');
  const fs::path direct = folder / fs::path(name).lexically_normal();
  if (fs::exists(direct)) return direct.string();
  const std::string wanted = lower(fs::path(name).filename().string());
  if (fs::is_directory(folder)) {
    for (const fs::directory_entry& entry : fs::directory_iterator(folder)) {
      if (lower(entry.path().filename().string()) == wanted) return entry.path().string();
    }
  }
  return "";
}

Eigen::Vector3f diffuse_colour(const aiMaterial& material) {
  aiColor4D colour(1, 1, 1, 1);
  if (material.Get(AI_MATKEY_COLOR_DIFFUSE, colour) != AI_SUCCESS) colour = aiColor4D(1, 1, 1, 1);
  return Eigen::Vector3f(colour.r, colour.g, colour.b).cwiseMax(0.0f).cwiseMin(1.0f);
}

// Texture images are read once per file, whichever materials share them.
const Image& cached_image(std::map<std::string, Image>& cache, const std::string& file) {
  auto it = cache.find(file);
  if (it == cache.end()) it = cache.emplace(file, read_image(file)).first;
  return it->second;
}

void add_triangle(Mesh& mesh, const Eigen::Vector3f* p, const Eigen::Vector2f* uv,
                  std::map<std::pair<int, std::array<float, 3>>, Mesh::VertexHandle>& welded,
                  int part, int& isolated) {
  Mesh::VertexHandle v[3];
  for (int k = 0; k < 3; ++k) {
    const auto key = std::make_pair(part, std::array<float, 3>{p[k].x(), p[k].y(), p[k].z()});
    auto it = welded.find(key);
    if (it == welded.end()) {
      it = welded.emplace(key, mesh.add_vertex(Mesh::Point(p[k].x(), p[k].y(), p[k].z()))).first;
    }
    v[k] = it->second;
  }
  if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) return;  // collapsed: no area to render
  Mesh::FaceHandle face = mesh.add_face(v[0], v[1], v[2]);
  if (!face.is_valid()) {
    // A non-manifold configuration (an edge with a third face, a flipped neighbour): keep the
    // triangle, on its own copy of the corners.
    for (int k = 0; k < 3; ++k) v[k] = mesh.add_vertex(Mesh::Point(p[k].x(), p[k].y(), p[k].z()));
    face = mesh.add_face(v[0], v[1], v[2]);
    ++isolated;
  }
  for (const Mesh::HalfedgeHandle h : mesh.fh_range(face)) {
    for (int k = 0; k < 3; ++k) {
      if (mesh.to_vertex_handle(h) == v[k]) mesh.set_texcoord2D(h, {uv[k].x(), uv[k].y()});
    }
  }
}

}  // namespace

ImportedAsset import_asset(const std::string& path, const AssetImportOptions& options) {
  if (!fs::is_regular_file(path)) throw file_error(path, "asset file does not exist");
  Assimp::Importer importer;
  // Lines and points are split off and dropped; node transforms are baked into the vertices.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_PreTransformVertices | aiProcess_SortByPType |
                aiProcess_JoinIdenticalVertices | aiProcess_ValidateDataStructure);
  if (scene == nullptr) {
    throw file_error(path, std::string("assimp cannot read it: ") + importer.GetErrorString());
  }
  const fs::path folder = fs::path(path).parent_path();
  ImportedAsset asset;
  std::map<std::string, Image> images;
  std::map<unsigned, MaterialFaces> by_material;
  bool any_uvs = false;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh& mesh = *scene->mMeshes[m];
    if (!(mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    const bool has_uvs = mesh.HasTextureCoords(0);
    any_uvs = any_uvs || has_uvs;
    MaterialFaces& faces = by_material[mesh.mMaterialIndex];
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;
      for (int k = 0; k < 3; ++k) {
        const aiVector3D& p = mesh.mVertices[face.mIndices[k]];
        faces.corners.emplace_back(p.x, p.y, p.z);
        if (has_uvs) {
          const aiVector3D& t = mesh.mTextureCoords[0][face.mIndices[k]];
          faces.part.uvs.emplace_back(t.x, t.y);
        } else {
          faces.part.uvs.emplace_back(0.5f, 0.5f);
        }
      }
    }
    faces.uvs_missing = faces.uvs_missing || !has_uvs;
  }
  if (by_material.empty()) throw file_error(path, "has no triangles");
  if (!any_uvs) throw file_error(path, "has no texture coordinates");

  std::vector<AtlasPart> parts;  // `images` holds their textures
  std::vector<const MaterialFaces*> order;
  for (auto& [index, faces] : by_material) {
    if (faces.corners.empty()) continue;
    const aiMaterial& material = *scene->mMaterials[index];
    faces.part.colour = diffuse_colour(material);
    aiString name;
    std::string file;
    if (material.GetTexture(aiTextureType_DIFFUSE, 0, &name) == AI_SUCCESS && name.length > 0) {
      if (name.C_Str()[0] == '*') {
        throw file_error(path, "embedded textures are not supported (material " +
                                   std::string(material.GetName().C_Str()) + ")");
      }
      file = resolve_texture(folder, name.C_Str());
      if (file.empty()) {
        throw file_error(
            path, "names texture '" + std::string(name.C_Str()) + "', which is not beside it");
      }
    } else if (!options.texture_override.empty()) {
      file = resolve_texture(folder, options.texture_override);
      if (file.empty()) {
        throw file_error(path, "texture override '" + options.texture_override + "' not found");
      }
      asset.notes.push_back("material '" + std::string(material.GetName().C_Str()) +
                            "' names no texture; using " + options.texture_override);
    }
    if (!file.empty() && faces.uvs_missing) {
      asset.notes.push_back("material '" + std::string(material.GetName().C_Str()) +
                            "' has faces without UVs; showing its diffuse colour");
    } else if (!file.empty()) {
      faces.part.texture = &cached_image(images, file);
      ++asset.textured_materials;
    }
    ++asset.materials;
    parts.push_back(faces.part);
    order.push_back(&faces);
  }
  const TextureAtlas atlas = bake_texture_atlas(parts, options.atlas_max_side);
  asset.texture = atlas.image;

  std::map<std::pair<int, std::array<float, 3>>, Mesh::VertexHandle> welded;
  // add_face reports each non-manifold face on OpenMesh's error stream; add_triangle handles them.
  omerr().disable();
  for (size_t p = 0; p < order.size(); ++p) {
    const std::vector<Eigen::Vector3f>& corners = order[p]->corners;
    for (size_t c = 0; c + 2 < corners.size(); c += 3) {
      add_triangle(asset.mesh, &corners[c], &atlas.uvs[p][c], welded, int(p), asset.isolated_faces);
    }
  }
  omerr().enable();
  if (asset.mesh.n_faces() == 0) throw file_error(path, "has only degenerate triangles");
  asset.mesh.update_normals();
  return asset;
}

}  // namespace meshinv
