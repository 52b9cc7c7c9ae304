#pragma once
// Real 3D assets (OBJ, glTF, AC3D .acc, MS3D, COLLADA, … whatever assimp reads) as one meshinv
// mesh with wedge UVs and one RGB texture: node transforms applied, polygons triangulated, every
// material's texture (or its diffuse colour) baked into one atlas (texture_atlas.h). All assimp
// use is inside asset_import.cpp.
#include <string>
#include <vector>

#include "geometry/image_io.h"
#include "geometry/mesh.h"

namespace meshinv {

struct AssetImportOptions {
  // Texture for materials that name none (or a missing one), relative to the asset file; empty:
  // such materials show their diffuse colour. (Trigger Rally's `evo` OBJs name a material their
  // MTL lacks.)
  std::string texture_override;
  int atlas_max_side = 2048;
};

struct ImportedAsset {
  Mesh mesh;                       // the file's units and axes; wedge UVs index `texture`
  Image texture;                   // RGB in [0, 1]
  int materials = 0;               // materials that faces use
  int textured_materials = 0;      // of which with a texture image
  int isolated_faces = 0;          // faces OpenMesh refused as non-manifold, kept with own vertices
  std::vector<std::string> notes;  // what was substituted (missing textures, …), for the log
};

// Throws meshinv::Error naming `path` if the file is missing or assimp cannot read it, if it has
// no triangles, if no part has texture coordinates, or if a named texture cannot be read.
ImportedAsset import_asset(const std::string& path, const AssetImportOptions& options = {});

}  // namespace meshinv
