#include "core/pseudogt/asset_shapes.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/dataset/random_view.h"
#include "core/pseudogt/mesh_map_file.h"
#include "core/render/renderer.h"
#include "geometry/contact_sheet.h"
#include "geometry/error.h"
#include "geometry/mesh_io.h"
#include "geometry/mesh_map_decoder.h"
#include "geometry/metrics/surface_distance.h"
#include "geometry/metrics/surface_samples.h"
#include "geometry/npy.h"

namespace meshinv::pseudogt {
namespace {

using Json = nlohmann::json;

// AssetShapeMetrics::texture_spread of RGBA textures of one size (Welford's running variance).
void measure_texture_spread(const std::vector<std::string>& paths, AssetShapeMetrics& result) {
  if (paths.empty()) return;
  std::vector<double> mean, m2;
  std::vector<int> seen;
  int width = 0, height = 0;
  for (const std::string& path : paths) {
    const Image texture = read_image(path);
    if (mean.empty()) {
      width = texture.width;
      height = texture.height;
      mean.assign(size_t(width) * size_t(height) * 3, 0.0);
      m2.assign(mean.size(), 0.0);
      seen.assign(size_t(width) * size_t(height), 0);
    }
    if (texture.width != width || texture.height != height || texture.channels != 4) {
      throw file_error(path, "is not an RGBA texture of the asset's other textures' size");
    }
    for (size_t t = 0; t < seen.size(); ++t) {
      if (texture.pixels[4 * t + 3] <= 0.5f) continue;
      const int n = ++seen[t];
      for (size_t c = 0; c < 3; ++c) {
        const double x = texture.pixels[4 * t + c];
        const double delta = x - mean[3 * t + c];
        mean[3 * t + c] += delta / n;
        m2[3 * t + c] += delta * (x - mean[3 * t + c]);
      }
    }
  }
  double sum = 0;
  long count = 0;
  for (size_t t = 0; t < seen.size(); ++t) {
    if (seen[t] < 2) continue;
    double deviation = 0;
    for (size_t c = 0; c < 3; ++c) deviation += std::sqrt(m2[3 * t + c] / (seen[t] - 1)) / 3;
    sum += deviation;
    ++count;
  }
  result.texture_spread = count ? sum / double(count) : 0;
  result.texture_spread_texels = count;
}

// The mesh from kShapeViews, composited on white.
std::vector<Image> view_pictures(const MeshArrays& mesh, const MatrixX3fR& vertices, int size) {
  std::vector<Image> pictures;
  for (const auto& [azimuth, elevation] : kShapeViews) {
    WeakPerspectiveCamera<float> camera;
    camera.scale = kShapeViewScale;
    camera.quaternion = dataset::view_quaternion(azimuth, elevation);
    const Image rgba = shaded_mesh_picture(mesh, vertices, camera, size);
    Image picture(size, size, 3);
    for (size_t p = 0; p < size_t(size) * size_t(size); ++p) {
      const float a = rgba.pixels[4 * p + 3];
      for (int c = 0; c < 3; ++c) picture.pixels[3 * p + c] = a * rgba.pixels[4 * p + c] + 1 - a;
    }
    pictures.push_back(picture);
  }
  return pictures;
}

AssetShapeMetrics compare_one(const Mesh& template_mesh, const MeshArrays& template_arrays,
                              const AssetShapes& asset,
                              const metrics::SurfaceComparisonOptions& options, int picture_size) {
  AssetShapeMetrics result;
  result.asset = asset.asset;
  result.items = int(asset.mesh_maps.size());
  if (asset.gt_mesh.empty()) {
    result.error = "the dataset names no gt_mesh";
    return result;
  }
  try {
    const MeshArrays truth = extract_mesh_arrays(read_mesh(asset.gt_mesh).mesh);
    const Eigen::MatrixX3d truth_samples =
        metrics::sample_surface(truth.vertices, truth.faces, options.samples, options.seed + 1);
    const metrics::SurfaceDistance to_truth(truth.vertices, truth.faces);
    const MeshMapDecoder decoder(template_mesh, kMeshMapSize, kMeshMapSize);

    std::vector<float> last_map;
    metrics::SurfaceComparison last;
    MatrixX3fR first_vertices, last_vertices;
    result.fscores.assign(options.thresholds.size(), metrics::FscoreAt());
    for (const std::string& path : asset.mesh_maps) {
      const PlanarMap map = read_mesh_map(path);
      const std::vector<float> values(map.values.data(), map.values.data() + map.values.size());
      if (values != last_map) {  // a per-asset set shares one map: measure it once
        last_vertices = decoder.vertices(map);
        const Eigen::MatrixX3d samples = metrics::sample_surface(
            last_vertices, template_arrays.faces, options.samples, options.seed);
        const metrics::SurfaceDistance to_item(last_vertices, template_arrays.faces);
        last = metrics::compare_surface_distances(to_truth.squared_distances(samples),
                                                  to_item.squared_distances(truth_samples),
                                                  options.thresholds);
        last_map = values;
        ++result.distinct_meshes;
        if (result.distinct_meshes == 1) first_vertices = last_vertices;
      }
      result.chamfer_l2 += last.chamfer_l2 / double(result.items);
      for (size_t t = 0; t < last.fscores.size(); ++t) {
        result.fscores[t].threshold = last.fscores[t].threshold;
        result.fscores[t].precision += last.fscores[t].precision / double(result.items);
        result.fscores[t].recall += last.fscores[t].recall / double(result.items);
        result.fscores[t].fscore += last.fscores[t].fscore / double(result.items);
      }
    }
    measure_texture_spread(asset.textures, result);
    if (picture_size > 0 && result.items > 0) {
      std::vector<Image> row = view_pictures(truth, truth.vertices, picture_size);
      for (const MatrixX3fR* vertices : {&first_vertices, &last_vertices}) {
        const std::vector<Image> pictures = view_pictures(template_arrays, *vertices, picture_size);
        row.insert(row.end(), pictures.begin(), pictures.end());
      }
      result.picture = contact_sheet(row, int(row.size()), 2);
    }
  } catch (const std::exception& error) {
    result = AssetShapeMetrics();
    result.asset = asset.asset;
    result.items = int(asset.mesh_maps.size());
    result.error = error.what();
  }
  return result;
}

}  // namespace

Image shaded_mesh_picture(const MeshArrays& mesh, const MatrixX3fR& vertices,
                          const WeakPerspectiveCamera<float>& camera, int size) {
  render::RenderSettings settings;
  settings.width = settings.height = size;
  settings.soft_silhouette = false;
  settings.shading = true;
  settings.threads = 1;
  render::Renderer renderer(settings);
  PlanarMap grey(3, 2, 2);
  grey.values.setConstant(0.6f);
  const render::RenderResult& r = renderer.render(project(camera, vertices), mesh, grey);
  Image picture(size, size, 4);
  for (size_t p = 0; p < r.hard_mask.pixels.size(); ++p) {
    for (int c = 0; c < 3; ++c) picture.pixels[4 * p + c] = 0.5f * r.image.pixels[3 * p + c] + 0.5f;
    picture.pixels[4 * p + 3] = r.hard_mask.pixels[p];
  }
  return picture;
}

std::vector<AssetShapeMetrics> compare_asset_shapes(
    const Mesh& template_mesh, const std::vector<AssetShapes>& assets,
    const metrics::SurfaceComparisonOptions& options, int picture_size, int threads) {
  const MeshArrays template_arrays = extract_mesh_arrays(template_mesh);
  std::vector<AssetShapeMetrics> results(assets.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(std::max(1, threads))
  for (size_t a = 0; a < assets.size(); ++a) {
    results[a] = compare_one(template_mesh, template_arrays, assets[a], options, picture_size);
  }
  return results;
}

Json asset_shapes_json(const std::vector<AssetShapeMetrics>& shapes) {
  Json per_asset = Json::array();
  double chamfer_sum = 0, spread_sum = 0;
  std::vector<metrics::FscoreAt> fscore_sums;  // thresholds and summed F-scores
  int measured = 0;
  auto key_of = [](double threshold) {
    char key[32];
    std::snprintf(key, sizeof key, "%g", threshold);
    return std::string(key);
  };
  for (const AssetShapeMetrics& m : shapes) {
    Json j = {{"asset", m.asset}, {"items", m.items}};
    if (!m.error.empty()) {
      j["error"] = m.error;
    } else {
      j["distinct_meshes"] = m.distinct_meshes;
      j["chamfer_l2"] = m.chamfer_l2;
      Json f = Json::object();
      if (fscore_sums.empty()) {
        for (const metrics::FscoreAt& at : m.fscores) {
          fscore_sums.push_back(metrics::FscoreAt{at.threshold, 0, 0, 0});
        }
      }
      for (size_t t = 0; t < m.fscores.size(); ++t) {
        f[key_of(m.fscores[t].threshold)] = {{"fscore", m.fscores[t].fscore},
                                             {"precision", m.fscores[t].precision},
                                             {"recall", m.fscores[t].recall}};
        fscore_sums[t].fscore += m.fscores[t].fscore;
      }
      j["fscore"] = f;
      j["texture_spread"] = {{"std", m.texture_spread}, {"texels", m.texture_spread_texels}};
      chamfer_sum += m.chamfer_l2;
      spread_sum += m.texture_spread;
      ++measured;
    }
    per_asset.push_back(j);
  }
  Json mean = {{"assets", measured}, {"chamfer_l2", measured ? chamfer_sum / measured : 0.0}};
  Json f = Json::object();
  for (const metrics::FscoreAt& at : fscore_sums) f[key_of(at.threshold)] = at.fscore / measured;
  mean["fscore"] = f;
  mean["texture_spread"] = measured ? spread_sum / measured : 0.0;
  return {{"mean_over_assets", mean}, {"assets", per_asset}};
}

}  // namespace meshinv::pseudogt
