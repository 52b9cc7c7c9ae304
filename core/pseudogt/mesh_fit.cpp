#include "core/pseudogt/mesh_fit.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <random>
#include <string>

#include "core/inversion/inverter.h"
#include "core/inversion/prepare_photo.h"
#include "core/loss/chamfer_mask.h"
#include "core/loss/silhouette_baselines.h"
#include "core/loss/smoothness.h"
#include "core/nn/adam.h"
#include "geometry/error.h"

namespace meshinv::pseudogt {
namespace {

// The renderer needs a texture; the fit only uses silhouettes, so any one will do.
PlanarMap blank_texture() { return PlanarMap(3, 2, 2); }

render::RenderSettings fit_render_settings(int size, int threads) {
  render::RenderSettings settings;
  settings.width = settings.height = size;
  settings.threads = threads;
  return settings;
}

// 1 over the first half of `n` iterations, then linearly down to `last` at iteration n − 1
// (MeshFitOptions' schedule).
double second_half_ramp(int i, int n, double last) {
  const double half = 0.5 * n;
  if (i < half) return 1.0;
  return 1.0 - (1.0 - last) * (i - half) / std::max(1.0, n - 1 - half);
}

// The binary mask cropped and resized as prepare_photo does (cv2 INTER_LINEAR pixel centres), but
// thresholded at 0.5: prepare_photo's 0.95 (the inversion's, method-reference §5) erodes the
// outline by about half a pixel, and a fit to an eroded mask comes out shrunk.
Image fit_target_mask(const Image& mask, const inversion::CropBox& crop, int size) {
  Image target(size, size, 1);
  const double step = crop.side / double(size);
  auto binary = [&](int x, int y) {
    if (x < 0 || y < 0 || x >= mask.width || y >= mask.height) return 0.0;
    return mask.at(x, y, 0) > kMaskThreshold ? 1.0 : 0.0;
  };
  for (int y = 0; y < size; ++y) {
    const double sy = crop.y0 + (y + 0.5) * step - 0.5;
    const int y0 = int(std::floor(sy));
    const double fy = sy - y0;
    for (int x = 0; x < size; ++x) {
      const double sx = crop.x0 + (x + 0.5) * step - 0.5;
      const int x0 = int(std::floor(sx));
      const double fx = sx - x0;
      const double value = (1 - fy) * ((1 - fx) * binary(x0, y0) + fx * binary(x0 + 1, y0)) +
                           fy * ((1 - fx) * binary(x0, y0 + 1) + fx * binary(x0 + 1, y0 + 1));
      target.at(x, y, 0) = value >= 0.5 ? 1.0f : 0.0f;
    }
  }
  return target;
}

}  // namespace

MeshFitter::MeshFitter(const Mesh& template_mesh, const MeshFitOptions& options)
    : options_(options),
      template_(template_mesh),
      mesh_(extract_mesh_arrays(template_mesh)),
      decoder_(template_mesh, kMeshMapSize),
      texture_(blank_texture()),
      zero_image_gradient_(options.fit_size, options.fit_size, 3) {
  if (options_.iterations < 0 || options_.fit_size < 16) {
    throw Error("mesh fit: needs iterations ≥ 0 and a fit size ≥ 16");
  }
}

MatrixX3fR MeshFitter::vertices_of_half_map(const PlanarMap& half_map, PlanarMap* full_map) const {
  return decoder_.vertices(half_map, full_map);
}

FitView MeshFitter::prepare_view(const Image& mask,
                                 const WeakPerspectiveCamera<float>& camera) const {
  // prepare_photo wants a photo: the mask stands in (only the mask crop is used).
  const inversion::PreparedPhoto prepared = [&] {
    try {
      return inversion::prepare_photo(mask, mask, options_.fit_size);
    } catch (const Error& error) {
      throw RefusedView(RefusedView::Cause::mask, error.what());
    }
  }();
  FitView view;
  view.camera = camera;
  view.crop_camera = inversion::camera_in_crop(camera, prepared);
  view.target = fit_target_mask(mask, prepared.crop, options_.fit_size);
  {
    const MatrixX3fR ndc = project(camera, decoder_.template_vertices(), options_.quaternion_mode);
    const Eigen::Vector3f lo = ndc.colwise().minCoeff(), hi = ndc.colwise().maxCoeff();
    if (!ndc.allFinite() || lo.x() > 1 || lo.y() > 1 || hi.x() < -1 || hi.y() < -1) {
      throw RefusedView(RefusedView::Cause::camera, "the camera puts the object off-screen");
    }
  }
  view.mask = Image(mask.width, mask.height, 1);
  for (int y = 0; y < mask.height; ++y) {
    for (int x = 0; x < mask.width; ++x) {
      view.mask.at(x, y, 0) = mask.at(x, y, 0) > kMaskThreshold ? 1.0f : 0.0f;
    }
  }
  check_first_step(view);
  return view;
}

MeshFitter::ViewStep MeshFitter::view_step(const FitView& view, loss::ChamferMask& chamfer,
                                           render::Renderer& renderer, const MatrixX3fR& vertices,
                                           double chamfer_weight, float view_share) const {
  const MatrixX3fR ndc = project(view.crop_camera, vertices, options_.quaternion_mode);
  const loss::ChamferMaskValue& mask_term = chamfer.evaluate(ndc);
  const render::RenderResult& r = renderer.render(ndc, mesh_, texture_);
  const loss::ImageLossValue silhouette = loss::iou_mask_loss(r.soft_mask, view.target);
  ViewStep step;
  step.loss = chamfer_weight * mask_term.value + options_.silhouette_weight * silhouette.value;

  Image soft_gradient = silhouette.gradient;
  for (float& g : soft_gradient.pixels) g *= float(options_.silhouette_weight) * view_share;
  const render::RenderGradient& rg = renderer.backward(zero_image_gradient_, &soft_gradient);
  const MatrixX3fR ndc_gradient = rg.ndc + float(chamfer_weight) * view_share * mask_term.gradient;
  step.vertex_gradient =
      project_backward(view.crop_camera, vertices, ndc_gradient, options_.quaternion_mode).vertices;
  return step;
}

void MeshFitter::check_first_step(const FitView& view) const {
  loss::ChamferMask chamfer(view.target, options_.threads);
  render::Renderer renderer(fit_render_settings(options_.fit_size, options_.threads));
  const PlanarMap zero_half(3, kMeshMapSize, kMeshMapSize / 2);
  try {
    const ViewStep step = view_step(view, chamfer, renderer, vertices_of_half_map(zero_half),
                                    options_.chamfer_mask_weight, 1.0f);
    if (std::isfinite(step.loss) && step.vertex_gradient.allFinite()) return;
  } catch (const Error&) {
    // The Chamfer term refuses non-finite positions: the same verdict.
  }
  throw RefusedView(RefusedView::Cause::camera,
                    "the mesh fit is not finite under this camera (its scale is " +
                        std::to_string(view.camera.scale) + ")");
}

MeshFit MeshFitter::fit(const Image& mask, const WeakPerspectiveCamera<float>& camera) {
  return fit(std::vector<FitView>{prepare_view(mask, camera)});
}

MeshFit MeshFitter::fit(const std::vector<FitView>& views) {
  if (views.empty()) throw Error("mesh fit: no view to fit");
  std::vector<std::unique_ptr<loss::ChamferMask>> chamfers;
  for (const FitView& view : views) {
    if (view.target.width != options_.fit_size || view.target.height != options_.fit_size) {
      throw Error("mesh fit: a view was prepared for another fit size");
    }
    chamfers.push_back(std::make_unique<loss::ChamferMask>(view.target, options_.threads));
  }
  const loss::Smoothness smoothness(template_);
  render::Renderer renderer(fit_render_settings(options_.fit_size, options_.threads));

  nn::Parameter half;
  half.name = "half_mesh_map";
  half.resize({1, 3, kMeshMapSize, kMeshMapSize / 2});
  half.value.set_zero();
  nn::AdamOptions adam_options;
  adam_options.learning_rate = options_.learning_rate;
  nn::Adam adam({&half}, adam_options);

  const int batch = std::max(1, std::min(options_.views_per_step, int(views.size())));
  std::vector<int> order(views.size());
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 draw(options_.seed);

  MeshFit result;
  PlanarMap half_map(3, kMeshMapSize, kMeshMapSize / 2);
  for (int it = 0; it < options_.iterations; ++it) {
    std::copy_n(half.value.data(), half_map.values.size(), half_map.values.data());
    const MatrixX3fR vertices = vertices_of_half_map(half_map);
    if (batch < int(views.size())) {
      for (int b = 0; b < batch; ++b) {  // the first `batch` of a partial Fisher–Yates shuffle
        const int pick = b + int(draw() % std::uint64_t(order.size() - b));
        std::swap(order[size_t(b)], order[size_t(pick)]);
      }
    }

    const double chamfer_weight =
        options_.chamfer_mask_weight *
        second_half_ramp(it, options_.iterations, options_.chamfer_mask_final_fraction);
    const float view_share = 1.0f / float(batch);  // the loss is the mean over the step's views
    double loss = 0;
    MatrixX3fR vertex_gradient = MatrixX3fR::Zero(vertices.rows(), 3);
    for (int b = 0; b < batch; ++b) {
      const int v = order[size_t(b)];
      const ViewStep step = view_step(views[size_t(v)], *chamfers[size_t(v)], renderer, vertices,
                                      chamfer_weight, view_share);
      loss += step.loss / batch;
      vertex_gradient += step.vertex_gradient;
    }
    const loss::SmoothnessValue flat = smoothness.evaluate(vertices);
    result.losses.push_back(loss + options_.smoothness_weight * flat.value);
    vertex_gradient += float(options_.smoothness_weight) * flat.gradient;
    const PlanarMap map_gradient = decoder_.vertices_adjoint(vertex_gradient);
    std::copy_n(map_gradient.values.data(), map_gradient.values.size(), half.gradient.data());

    adam.options.learning_rate =
        options_.learning_rate * float(second_half_ramp(it, options_.iterations, 0.1));
    adam.step();
  }

  std::copy_n(half.value.data(), half_map.values.size(), half_map.values.data());
  result.vertices = vertices_of_half_map(half_map, &result.mesh_map);

  // The IoU of every view at its photo's own resolution, against its own mask.
  for (const FitView& view : views) {
    render::RenderSettings full = fit_render_settings(view.mask.width, options_.threads);
    full.height = view.mask.height;
    full.soft_silhouette = false;
    render::Renderer full_renderer(full);
    const render::RenderResult& final_render = full_renderer.render(
        project(view.camera, result.vertices, options_.quaternion_mode), mesh_, texture_);
    result.view_mask_ious.push_back(inversion::mask_iou(view.mask, final_render.hard_mask));
  }
  result.mask_iou =
      std::accumulate(result.view_mask_ious.begin(), result.view_mask_ious.end(), 0.0) /
      double(views.size());
  return result;
}

}  // namespace meshinv::pseudogt
