#pragma once
// The ConvMesh generator's configuration (method-reference §2.1): what differs between the
// official model and the smaller ones we train. Stored in the model file's metadata.
#include <array>
#include <cstdint>
#include <map>
#include <string>

#include "core/prior/model_axes.h"

namespace meshinv::prior {

// The architecture name in model files.
inline constexpr char kGeneratorArchitecture[] = "convmesh_generator";

// Template rings of method-reference §1.2.
inline constexpr int kCubTemplateRings = 16;
inline constexpr int kCarTemplateRings = 31;

// The official CUB model (method-reference §2.1, Appendix A): latent 64, 200 classes, 512²
// texture, 32² mesh map, 13.06 M parameters.
struct GeneratorConfig {
  int latent_dim = 64;
  int class_count = 200;  // 0: unconditional (no class embedding; the code is z alone)
  int mesh_resolution = 32;
  int texture_resolution = 512;
  // Output channels of: the fc map, blk1, blk2 (the shared trunk), blk3a, blk3b, blk4, blk5,
  // blk6 and blk3_mesh.
  std::array<int, 9> widths = {512, 512, 256, 256, 256, 128, 128, 64, 64};
  // Rings of the template sphere the mesh maps deform (method-reference §1.2): 16 for CUB (the
  // official checkpoints, whose files do not say), 31 for cars. A mesh map decoded on another
  // template gives another shape, so the model file records it.
  int template_rings = kCubTemplateRings;
  // Which canonical axes are the object's up and front (model_axes.h), for the output frames.
  ModelAxes axes;

  // Size of the code w = cat(z, embedding(class)) every conditional layer sees.
  int code_dim() const { return class_count > 0 ? 2 * latent_dim : latent_dim; }
  // The fc map is (mesh/4) × (mesh/8): half width, two trunk upsamplings to the mesh map.
  int base_height() const { return mesh_resolution / 4; }
  int base_width() const { return mesh_resolution / 8; }

  // How many of the four texture blocks (blk3a, blk3b, blk4, blk5, in order) upsample ×2:
  // log2(texture / mesh), 4 for the official model (512 / 32), 2 for a 128² texture on a 32² mesh
  // map; 0 when the ratio is not 2, 4, 8 or 16.
  int texture_upsamplings() const;

  // Throws meshinv::Error (prefixed by `where`) unless the sizes fit the block layout: mesh
  // resolution a multiple of 8 in [8, 1024], texture = 2, 4, 8 or 16 × mesh and at most 4096,
  // widths and latent size in [1, 4096], class count in [0, 10⁶].
  void validate(const std::string& where) const;

  // The number of weights a network of this configuration holds at least (the fc map, the class
  // embedding and the blocks' 3×3 convolutions), without building it: a model file's metadata is
  // checked against the tensors it holds before anything that large is allocated.
  int64_t minimum_weight_count() const;

  std::map<std::string, std::string> to_metadata() const;
};

// Reads a configuration from model-file metadata (`where` names the file in errors).
GeneratorConfig generator_config_from_metadata(const std::map<std::string, std::string>& metadata,
                                               const std::string& where);

}  // namespace meshinv::prior
