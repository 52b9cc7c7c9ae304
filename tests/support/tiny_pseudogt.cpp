#include "tests/support/tiny_pseudogt.h"

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <random>

#include "core/prior/generator.h"
#include "core/pseudogt/mesh_map_file.h"
#include "core/pseudogt/pseudogt_set.h"
#include "core/render/renderer.h"
#include "geometry/camera_json.h"
#include "geometry/error.h"
#include "geometry/image_io.h"
#include "geometry/mesh_arrays.h"
#include "geometry/mesh_map_decoder.h"
#include "geometry/template_sphere.h"
#include "geometry/texture_image.h"

namespace meshinv::test {
namespace {

constexpr int kMeshResolution = pseudogt::kMeshMapSize;

PlanarMap resized_texture(const Image& photo, int size) {
  PlanarMap texture(3, size, size);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const int sx = std::min(photo.width - 1, x * photo.width / size);
      const int sy = std::min(photo.height - 1, y * photo.height / size);
      for (int c = 0; c < 3; ++c) texture.at(c, y, x) = 2 * photo.at(sx, sy, c) - 1;
    }
  }
  return texture;
}

}  // namespace

void write_tiny_pseudogt(const std::string& folder, const TinyPseudoGtOptions& options) {
  namespace fs = std::filesystem;
  fs::create_directories(fs::path(folder) / "items");
  const Mesh sphere = make_template_sphere(options.rings);
  const MeshArrays mesh = extract_mesh_arrays(sphere);
  const MeshMapDecoder decoder(sphere, kMeshResolution, kMeshResolution);
  const Image chicken =
      read_image(std::string(MESHINV_TEST_DATA_DIR) + "/real/chicken/chicken.jpg");
  const PlanarMap texture = resized_texture(chicken, options.texture_resolution);

  // Shapes from a random generator with a live mesh head (its init leaves it at zero).
  prior::GeneratorConfig config;
  config.latent_dim = 4;
  config.class_count = 0;
  config.mesh_resolution = kMeshResolution;
  config.texture_resolution = 2 * kMeshResolution;
  config.widths = {8, 8, 8, 4, 4, 4, 4, 4, 8};
  prior::Generator generator(config);
  generator.initialize_weights(options.seed);
  std::mt19937 rng(options.seed);
  std::normal_distribution<float> normal;
  for (const nn::StateEntry& entry : generator.state()) {
    if (entry.name.rfind("conv_mesh.", 0) != 0) continue;
    for (float& w : entry.tensor->flat()) w = 0.02f * normal(rng);
  }

  render::RenderSettings settings;
  settings.width = settings.height = options.photo_size;
  settings.soft_silhouette = false;
  render::Renderer renderer(settings);
  std::vector<pseudogt::PseudoGtRow> rows;
  std::uniform_real_distribution<float> angle(-3.14159f, 3.14159f);
  for (int i = 0; i < options.items; ++i) {
    nn::Tensor z(1, config.latent_dim);
    for (float& v : z.flat()) v = normal(rng);
    const prior::GeneratorOutput& out = generator.forward(z, {});
    PlanarMap mesh_map(3, kMeshResolution, kMeshResolution);
    mesh_map.values = out.mesh_map.flat();
    const MatrixX3fR vertices = decoder.vertices(mesh_map);

    WeakPerspectiveCamera<float> camera;
    camera.scale = 0.7f;
    camera.tx = 0.05f * normal(rng);
    camera.ty = 0.05f * normal(rng);
    const float yaw = angle(rng), pitch = 0.3f * normal(rng);
    // q = q_pitch(x) ⊗ q_yaw(y), unit length.
    const Eigen::Quaternionf q = Eigen::AngleAxisf(pitch, Eigen::Vector3f::UnitX()) *
                                 Eigen::AngleAxisf(yaw, Eigen::Vector3f::UnitY());
    camera.quaternion = Eigen::Vector4f(q.w(), q.x(), q.y(), q.z());
    const render::RenderResult& r = renderer.render(project(camera, vertices), mesh, texture);
    Image photo(options.photo_size, options.photo_size, 3),
        mask(options.photo_size, options.photo_size, 1);
    for (size_t p = 0; p < mask.pixels.size(); ++p) {
      mask.pixels[p] = r.hard_mask.pixels[p];
      // Background white, as cropped photos are (method-reference §9).
      for (int c = 0; c < 3; ++c) {
        const float m = r.hard_mask.pixels[p];
        photo.pixels[p * 3 + c] = m * image_value(r.image.pixels[p * 3 + c]) + (1 - m);
      }
    }
    // Visibility: the texels the rendered pixels read (§7 step 2).
    Image ones(options.photo_size, options.photo_size, 3);
    std::fill(ones.pixels.begin(), ones.pixels.end(), 1.0f);
    const render::RenderGradient& g = renderer.backward(ones, nullptr);
    const int t = options.texture_resolution;
    Image rgba(t, t, 4);
    for (int y = 0; y < t; ++y) {
      for (int x = 0; x < t; ++x) {
        bool visible = false;
        for (int c = 0; c < 3; ++c) visible = visible || g.texture.at(c, y, x) != 0.0f;
        for (int c = 0; c < 3; ++c)
          rgba.at(x, y, c) = visible ? image_value(texture.at(c, y, x)) : 0;
        rgba.at(x, y, 3) = visible ? 1.0f : 0.0f;
      }
    }
    const std::string id = "item" + std::to_string(i);
    const std::string base = "items/" + id;
    write_image(folder + "/" + base + "_texture.png", rgba);
    pseudogt::write_mesh_map(folder + "/" + base + "_mesh_map.npy", mesh_map);
    write_camera_json(folder + "/" + base + "_camera.json", camera);
    write_image(folder + "/" + base + "_photo.png", photo);
    write_image(folder + "/" + base + "_mask.png", mask);
    pseudogt::PseudoGtRow row;
    row.id = id;
    row.asset = "asset" + std::to_string(i);
    row.class_index = i % options.class_count;
    row.texture = base + "_texture.png";
    row.mesh_map = base + "_mesh_map.npy";
    row.camera = base + "_camera.json";
    row.photo = base + "_photo.png";
    row.mask = base + "_mask.png";
    row.fit_iou = 1.0;
    row.visible_fraction = 0.4;
    rows.push_back(row);
  }
  rows.push_back(pseudogt::skipped_row("broken", "asset_x", 0, "no mask, fit failed"));
  const std::string manifest = folder + "/manifest.csv";
  pseudogt::write_pseudogt_manifest(manifest, manifest, rows);
}

}  // namespace meshinv::test
