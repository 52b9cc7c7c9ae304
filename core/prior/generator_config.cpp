#include "core/prior/generator_config.h"

#include <algorithm>
#include <sstream>
#include <vector>

#include "geometry/error.h"

namespace meshinv::prior {
namespace {

// The official model's blk3a, blk3b, blk4, blk5 each upsample ×2 (§2.1): texture = 16 × mesh.
// Smaller models upsample in only the first of them.
constexpr int kMaxTextureUpsamplings = 4;
constexpr int kMaxWidth = 4096;
// The official model's maps are 32² (mesh) and 512² (texture); these leave ample room above.
constexpr int kMaxMeshResolution = 1024;
constexpr int kMaxTextureResolution = 4096;

int parse_int(const std::map<std::string, std::string>& metadata, const std::string& key,
              const std::string& where) {
  const auto it = metadata.find(key);
  if (it == metadata.end()) throw file_error(where, "model metadata has no \"" + key + "\"");
  size_t used = 0;
  int value = 0;
  try {
    value = std::stoi(it->second, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != it->second.size()) {
    throw file_error(where,
                     "model metadata \"" + key + "\" = \"" + it->second + "\" is not an integer");
  }
  return value;
}

}  // namespace

int GeneratorConfig::texture_upsamplings() const {
  for (int k = 1; k <= kMaxTextureUpsamplings; ++k) {
    if (texture_resolution == (mesh_resolution << k)) return k;
  }
  return 0;
}

void GeneratorConfig::validate(const std::string& where) const {
  const auto fail = [&](const std::string& problem) { throw file_error(where, problem); };
  if (latent_dim < 1 || latent_dim > kMaxWidth) fail("latent_dim must be in [1, 4096]");
  if (class_count < 0 || class_count > 1000000) fail("class_count must be in [0, 10⁶]");
  if (mesh_resolution < 8 || mesh_resolution % 8 != 0 || mesh_resolution > kMaxMeshResolution) {
    fail("mesh_resolution " + std::to_string(mesh_resolution) +
         " is not a multiple of 8 in [8, 1024]");
  }
  if (texture_upsamplings() < 1) {
    fail("texture_resolution " + std::to_string(texture_resolution) +
         " must be 2, 4, 8 or 16 × mesh_resolution (" + std::to_string(mesh_resolution) + ")");
  }
  if (texture_resolution > kMaxTextureResolution) {
    fail("texture_resolution " + std::to_string(texture_resolution) + " is over 4096");
  }
  for (const int w : widths) {
    if (w < 1 || w > kMaxWidth) fail("every width must be in [1, 4096]");
  }
  if (template_rings != kCubTemplateRings && template_rings != kCarTemplateRings) {
    fail("template_rings must be 16 or 31, got " + std::to_string(template_rings));
  }
}

int64_t GeneratorConfig::minimum_weight_count() const {
  // A block from `in` to `out` channels has 3×3 convolutions in → min and min → out.
  const auto block = [](int64_t in, int64_t out) { return 9 * std::min(in, out) * (in + out); };
  const std::array<int64_t, 9> w = {widths[0], widths[1], widths[2], widths[3], widths[4],
                                    widths[5], widths[6], widths[7], widths[8]};
  int64_t count = int64_t(code_dim()) * w[0] * base_height() * base_width();
  count += int64_t(class_count) * latent_dim;
  for (size_t k = 0; k + 1 < 8; ++k) count += block(w[k], w[k + 1]);  // blk1 … blk6
  return count + block(w[2], w[8]);                                   // blk3_mesh
}

std::map<std::string, std::string> GeneratorConfig::to_metadata() const {
  std::ostringstream list;
  for (size_t i = 0; i < widths.size(); ++i) list << (i ? "," : "") << widths[i];
  std::map<std::string, std::string> metadata = {
      {"architecture", kGeneratorArchitecture},
      {"latent_dim", std::to_string(latent_dim)},
      {"class_count", std::to_string(class_count)},
      {"mesh_resolution", std::to_string(mesh_resolution)},
      {"texture_resolution", std::to_string(texture_resolution)},
      {"widths", list.str()},
      {"template_rings", std::to_string(template_rings)}};
  metadata.merge(model_axes_metadata(axes));
  return metadata;
}

GeneratorConfig generator_config_from_metadata(const std::map<std::string, std::string>& metadata,
                                               const std::string& where) {
  const auto architecture = metadata.find("architecture");
  if (architecture == metadata.end() || architecture->second != kGeneratorArchitecture) {
    throw file_error(where,
                     std::string("not a generator model (metadata \"architecture\" must be \"") +
                         kGeneratorArchitecture + "\")");
  }
  GeneratorConfig config;
  config.latent_dim = parse_int(metadata, "latent_dim", where);
  config.class_count = parse_int(metadata, "class_count", where);
  config.mesh_resolution = parse_int(metadata, "mesh_resolution", where);
  config.texture_resolution = parse_int(metadata, "texture_resolution", where);
  const auto widths = metadata.find("widths");
  if (widths == metadata.end()) throw file_error(where, "model metadata has no \"widths\"");
  std::istringstream in(widths->second);
  std::vector<int> values;
  for (std::string item; std::getline(in, item, ',');) {
    values.push_back(parse_int({{"widths", item}}, "widths", where));
  }
  if (values.size() != config.widths.size()) {
    throw file_error(
        where, "model metadata \"widths\" must list 9 integers, got \"" + widths->second + "\"");
  }
  std::copy(values.begin(), values.end(), config.widths.begin());
  if (metadata.count("template_rings")) {
    config.template_rings = parse_int(metadata, "template_rings", where);
  }
  config.axes = model_axes_from_metadata(metadata, where);
  config.validate(where);
  return config;
}

}  // namespace meshinv::prior
