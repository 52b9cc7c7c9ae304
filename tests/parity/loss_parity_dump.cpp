// Writes the inputs and our outputs (values, gradients, drawn subsample indices) of the inversion
// losses to .npy files, for loss_parity.py to recompute with PyTorch as the reference does.
// Usage: loss_parity_dump OUTPUT_FOLDER
#include <cmath>
#include <iostream>
#include <random>

#include "core/loss/chamfer_mask.h"
#include "core/loss/chamfer_texture_feature.h"
#include "core/loss/chamfer_texture_pixel.h"
#include "core/loss/latent.h"
#include "core/loss/silhouette_baselines.h"
#include "core/loss/smoothness.h"
#include "core/loss/texture_l1.h"
#include "geometry/mesh_arrays.h"
#include "geometry/mesh_map_decoder.h"
#include "geometry/npy.h"
#include "geometry/template_sphere.h"

using namespace meshinv;
using namespace meshinv::loss;

namespace {

std::string output_folder;
std::mt19937 rng(11);

void dump(const std::string& name, std::vector<size_t> shape, std::vector<float> values) {
  write_npy(output_folder + "/" + name + ".npy", {std::move(shape), std::move(values)});
}
void dump_image(const std::string& name, const Image& image) {
  dump(name, {size_t(image.height), size_t(image.width), size_t(image.channels)}, image.pixels);
}
void dump_map(const std::string& name, const PlanarMap& map) {
  dump(name, {size_t(map.channels), size_t(map.height), size_t(map.width)},
       std::vector<float>(map.values.data(), map.values.data() + map.values.size()));
}
void dump_indices(const std::string& name, const std::vector<int>& indices) {
  dump(name, {indices.size()}, std::vector<float>(indices.begin(), indices.end()));
}
// Values in double do not fit float32 .npy exactly: written as the float pair (hi, lo).
void dump_value(const std::string& name, double value) {
  const float hi = float(value), lo = float(value - double(hi));
  dump(name, {2}, {hi, lo});
}

Image random_image(int w, int h, int c, float lo, float hi) {
  std::uniform_real_distribution<float> u(lo, hi);
  Image image(w, h, c);
  for (float& v : image.pixels) v = u(rng);
  return image;
}

// An ellipse-shaped 0/1 mask with a ragged edge.
Image blob_mask(int w, int h, double cx, double cy, double rx, double ry) {
  std::uniform_real_distribution<double> jitter(-0.08, 0.08);
  Image mask(w, h, 1);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const double px = (2 * x + 1.0) / w - 1, py = 1 - (2 * y + 1.0) / h;
      const double r = std::hypot((px - cx) / rx, (py - cy) / ry);
      mask.at(x, y, 0) = r + jitter(rng) < 1 ? 1.0f : 0.0f;
    }
  }
  return mask;
}

// `directions`: the reference's render → photo alone, or with our reverse direction.
void dump_pixel_level(const std::string& tag, int size, int resolution,
                      const ChamferDirections& directions = kPredictionToTarget) {
  const Image target = random_image(size, size, 3, -1, 1),
              rendered = random_image(size, size, 3, -1, 1);
  const Image target_mask = blob_mask(size, size, 0.05, -0.1, 0.75, 0.6);
  const Image rendered_mask = blob_mask(size, size, -0.1, 0.05, 0.6, 0.7);
  ChamferTextureSettings settings;
  settings.resolution = resolution;
  ChamferTexturePixel loss(target, target_mask, settings, 99);
  Image gradient;
  loss.evaluate(rendered, rendered_mask, &gradient, directions);  // the stream moves on
  const ChamferTextureValue& value = loss.evaluate(rendered, rendered_mask, &gradient, directions);
  dump(tag + "_directions", {2}, {float(directions.to_target), float(directions.to_prediction)});
  dump_image(tag + "_target", target);
  dump_image(tag + "_target_mask", target_mask);
  dump_image(tag + "_rendered", rendered);
  dump_image(tag + "_rendered_mask", rendered_mask);
  dump_indices(tag + "_prediction_subset", value.prediction_subset);
  dump_indices(tag + "_target_subset", value.target_subset);
  dump_value(tag + "_value", value.value);
  dump_image(tag + "_gradient", gradient);
}

PlanarMap random_map(int c, int h, int w) {
  std::uniform_real_distribution<float> u(-0.2f, 1.0f);  // ReLU-like, some negative
  PlanarMap map(c, h, w);
  for (float& v : map.values) v = u(rng);
  return map;
}

void dump_feature_level(const std::string& tag, int channels, int size, int resolution) {
  const PlanarMap target = random_map(channels, size / 4, size / 4);
  const PlanarMap rendered = random_map(channels, size / 4, size / 4);
  const Image target_mask = blob_mask(size, size, 0.0, -0.05, 0.7, 0.65);
  const Image rendered_mask = blob_mask(size, size, -0.05, 0.1, 0.65, 0.6);
  ChamferTextureSettings settings;
  settings.resolution = resolution;
  ChamferTextureFeature loss(target, target_mask, settings, 7);
  PlanarMap gradient;
  const ChamferTextureValue& value = loss.evaluate(rendered, rendered_mask, &gradient);
  dump_map(tag + "_target", target);
  dump_map(tag + "_rendered", rendered);
  dump_image(tag + "_target_mask", target_mask);
  dump_image(tag + "_rendered_mask", rendered_mask);
  dump_indices(tag + "_prediction_subset", value.prediction_subset);
  dump_indices(tag + "_target_subset", value.target_subset);
  dump_value(tag + "_value", value.value);
  dump_map(tag + "_gradient", gradient);
}

void dump_chamfer_mask() {
  const Image target_mask = blob_mask(128, 128, 0.0, 0.0, 0.7, 0.5);
  std::uniform_real_distribution<float> u(-0.9f, 0.9f);
  MatrixX3fR ndc(482, 3);
  for (float& v : ndc.reshaped()) v = u(rng);
  ChamferMask loss(target_mask);
  const ChamferMaskValue& value = loss.evaluate(ndc);
  dump_image("mask_target_mask", target_mask);
  dump("mask_ndc", {482, 3}, std::vector<float>(ndc.data(), ndc.data() + ndc.size()));
  dump_value("mask_value", value.value);
  dump("mask_gradient", {482, 3},
       std::vector<float>(value.gradient.data(), value.gradient.data() + value.gradient.size()));
}

void dump_smoothness() {
  const Mesh sphere = make_template_sphere(16);
  const MeshMapDecoder decoder(sphere, 32, 32);
  PlanarMap map(3, 32, 32);
  std::normal_distribution<float> normal(0.0f, 0.1f);
  for (float& v : map.values) v = normal(rng);
  const MatrixX3fR vertices = decoder.vertices(map);
  const MeshArrays arrays = extract_mesh_arrays(sphere);
  const SmoothnessValue value = Smoothness(sphere).evaluate(vertices);
  const Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor> faces = arrays.faces.cast<float>();
  dump("smoothness_faces", {size_t(faces.rows()), 3},
       std::vector<float>(faces.data(), faces.data() + faces.size()));
  dump("smoothness_vertices", {size_t(vertices.rows()), 3},
       std::vector<float>(vertices.data(), vertices.data() + vertices.size()));
  dump_value("smoothness_value", value.value);
  dump("smoothness_gradient", {size_t(vertices.rows()), 3},
       std::vector<float>(value.gradient.data(), value.gradient.data() + value.gradient.size()));
}

void dump_latent() {
  std::normal_distribution<float> normal;
  Eigen::VectorXf z(64);
  for (float& v : z) v = normal(rng);
  const LatentValue value = latent_loss(z);
  dump("latent_z", {64}, std::vector<float>(z.data(), z.data() + 64));
  dump_value("latent_value", value.value);
  dump("latent_gradient", {64},
       std::vector<float>(value.gradient.data(), value.gradient.data() + 64));
}

void dump_baselines() {
  const Image soft = random_image(48, 40, 1, 0, 1), target_mask = blob_mask(48, 40, 0, 0, 0.6, 0.7);
  const Image rendered = random_image(48, 40, 3, -1, 1), target = random_image(48, 40, 3, -1, 1);
  dump_image("baseline_soft_mask", soft);
  dump_image("baseline_target_mask", target_mask);
  dump_image("baseline_rendered", rendered);
  dump_image("baseline_target", target);
  const ImageLossValue iou = iou_mask_loss(soft, target_mask);
  const ImageLossValue l1 = l1_mask_loss(soft, target_mask);
  const ImageLossValue texture = l1_texture_loss(rendered, target, target_mask);
  dump_value("baseline_iou_value", iou.value);
  dump_image("baseline_iou_gradient", iou.gradient);
  dump_value("baseline_l1_mask_value", l1.value);
  dump_image("baseline_l1_mask_gradient", l1.gradient);
  dump_value("baseline_l1_texture_value", texture.value);
  dump_image("baseline_l1_texture_gradient", texture.gradient);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: loss_parity_dump OUTPUT_FOLDER\n";
    return 2;
  }
  output_folder = argv[1];
  dump_pixel_level("pixel_subsampled", 96, 1500);  // ~4000 and ~3700 points: both drawn
  dump_pixel_level("pixel_full", 48, 8192);        // every point kept
  dump_pixel_level("pixel_reverse_subsampled", 96, 1500, {1.0, 0.75});
  dump_pixel_level("pixel_reverse_full", 48, 8192, {1.0, 0.75});
  dump_feature_level("feature_full", 64, 128, 4096);
  dump_feature_level("feature_subsampled", 16, 128, 300);
  dump_chamfer_mask();
  dump_smoothness();
  dump_latent();
  dump_baselines();
  return 0;
}
