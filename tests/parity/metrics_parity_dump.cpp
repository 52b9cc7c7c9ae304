// Writes random inputs and our evaluation metrics on them as .npy, for metrics_parity.py (a
// NumPy re-implementation of the same definitions): masked PSNR and SSIM, mask IoU (§8), Chamfer
// and F-score from distances, the log-log fit of the sensitivity study, and the camera alignment.
// Doubles are stored as float32 pairs (hi, lo) with hi + lo = the value.
// Usage: metrics_parity_dump FOLDER
#include <iostream>
#include <random>
#include <string>

#include "core/evaluation/camera_alignment.h"
#include "core/evaluation/latent_sensitivity.h"
#include "core/inversion/inverter.h"
#include "geometry/error.h"
#include "geometry/metrics/masked_psnr.h"
#include "geometry/metrics/masked_ssim.h"
#include "geometry/metrics/surface_chamfer.h"
#include "geometry/npy.h"

using namespace meshinv;

namespace {

std::string folder;

void write(const std::string& name, std::vector<size_t> shape, std::vector<float> values) {
  write_npy(folder + "/" + name + ".npy", {std::move(shape), std::move(values)});
}

void write_value(const std::string& name, double value) {
  const float hi = float(value);
  write(name, {2}, {hi, float(value - double(hi))});
}

void write_image_npy(const std::string& name, const Image& image) {
  write(name, {size_t(image.height), size_t(image.width), size_t(image.channels)}, image.pixels);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: metrics_parity_dump FOLDER\n";
    return 2;
  }
  folder = argv[1];
  try {
    std::mt19937 rng(17);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    const int w = 37, h = 29;
    Image a(w, h, 3), b(w, h, 3), region(w, h, 1), mask_a(w, h, 1), mask_b(w, h, 1);
    for (float& v : a.pixels) v = unit(rng);
    for (size_t i = 0; i < b.pixels.size(); ++i)
      b.pixels[i] = 0.7f * a.pixels[i] + 0.3f * unit(rng);
    for (float& v : region.pixels) v = unit(rng) < 0.6f ? 1.0f : 0.0f;
    for (float& v : mask_a.pixels) v = unit(rng) < 0.5f ? 1.0f : 0.0f;
    for (float& v : mask_b.pixels) v = unit(rng) < 0.4f ? 1.0f : 0.0f;
    write_image_npy("image_a", a);
    write_image_npy("image_b", b);
    write_image_npy("region", region);
    write_image_npy("mask_a", mask_a);
    write_image_npy("mask_b", mask_b);
    write_value("psnr", metrics::masked_psnr(a, b, region));
    write_value("ssim", metrics::masked_ssim(a, b, region));
    write_value("mask_iou", inversion::mask_iou(mask_a, mask_b));

    Eigen::VectorXd ab(500), ba(400);
    std::vector<float> ab_values, ba_values;
    for (Eigen::Index i = 0; i < ab.size(); ++i)
      ab[i] = std::pow(0.06 * unit(rng), 2), ab_values.push_back(float(ab[i]));
    for (Eigen::Index i = 0; i < ba.size(); ++i)
      ba[i] = std::pow(0.04 * unit(rng), 2), ba_values.push_back(float(ba[i]));
    // The comparison runs on the float32 values Python reads.
    for (Eigen::Index i = 0; i < ab.size(); ++i) ab[i] = double(ab_values[size_t(i)]);
    for (Eigen::Index i = 0; i < ba.size(); ++i) ba[i] = double(ba_values[size_t(i)]);
    write("a_to_b", {size_t(ab.size())}, ab_values);
    write("b_to_a", {size_t(ba.size())}, ba_values);
    const metrics::SurfaceComparison c =
        metrics::compare_surface_distances(ab, ba, metrics::kDefaultFscoreThresholds);
    write_value("chamfer_l2", c.chamfer_l2);
    for (size_t k = 0; k < c.fscores.size(); ++k) {
      write_value("fscore_" + std::to_string(k), c.fscores[k].fscore);
    }

    std::vector<double> x, y;
    std::vector<float> xy;
    for (int i = 0; i < 60; ++i) {
      const float xf = std::pow(10.0f, -12.0f + 10.0f * unit(rng));
      const float yf = 0.3f * std::pow(xf, 0.6f) * std::exp(0.3f * (unit(rng) - 0.5f));
      x.push_back(xf), y.push_back(yf), xy.push_back(xf), xy.push_back(yf);
    }
    write("fit_points", {60, 2}, xy);
    const evaluation::LossFit fit = evaluation::fit_log_log("test", x, y);
    write_value("fit_slope", fit.slope);
    write_value("fit_intercept", fit.intercept);
    write_value("fit_r_squared", fit.r_squared);

    MatrixX3fR vertices(50, 3);
    for (float& v : vertices.reshaped()) v = unit(rng) * 2 - 1;
    WeakPerspectiveCamera<float> reconstruction, truth;
    reconstruction.scale = 0.63f, reconstruction.tx = 0.1f, reconstruction.ty = -0.05f;
    reconstruction.quaternion = Eigen::Vector4f(0.9f, 0.2f, -0.3f, 0.1f);
    truth.scale = 0.55f, truth.tx = -0.02f, truth.ty = 0.07f;
    truth.quaternion = Eigen::Vector4f(0.6124f, 0.3536f, -0.6124f, 0.3536f).normalized();
    const MatrixX3fR aligned =
        evaluation::align_by_cameras(vertices, reconstruction, QuaternionMode::raw, truth);
    write("vertices", {50, 3}, std::vector<float>(vertices.data(), vertices.data() + 150));
    const auto r = reconstruction.to_vector(), t = truth.to_vector();
    write("cameras", {2, 7},
          {r[0], r[1], r[2], r[3], r[4], r[5], r[6], t[0], t[1], t[2], t[3], t[4], t[5], t[6]});
    write("aligned", {50, 3}, std::vector<float>(aligned.data(), aligned.data() + 150));
  } catch (const Error& error) {
    std::cerr << "metrics_parity_dump: " << error.what() << "\n";
    return 1;
  }
  return 0;
}
