#include "core/evaluation/latent_sensitivity.h"

#include <chrono>
#include <cmath>
#include <random>

#include "core/loss/chamfer_mask.h"
#include "core/loss/silhouette_baselines.h"
#include "core/prior/latent_sampling.h"
#include "core/render/renderer.h"
#include "core/render/turntable.h"
#include "geometry/error.h"
#include "geometry/mesh_map_decoder.h"
#include "geometry/metrics/surface_chamfer.h"
#include "geometry/template_sphere.h"

namespace meshinv::evaluation {
namespace {

constexpr int kDefaultEtaCount = 11;  // two per decade over [1e-6, 1e-1]

// The mask losses of one render against the target.
struct MaskLosses {
  double chamfer_mask = 0, soft_iou = 0, soft_l1 = 0, hard_iou = 0, hard_l1 = 0;
};

MaskLosses mask_losses(loss::ChamferMask& chamfer, const MatrixX3fR& ndc,
                       const render::RenderResult& render, const Image& target) {
  return {chamfer.evaluate(ndc).value, loss::iou_mask_loss(render.soft_mask, target).value,
          loss::l1_mask_loss(render.soft_mask, target).value,
          loss::iou_mask_loss(render.hard_mask, target).value,
          loss::l1_mask_loss(render.hard_mask, target).value};
}

}  // namespace

double sensitivity_loss(const SensitivityPoint& point, size_t index) {
  const double values[] = {point.chamfer_mask, point.soft_iou, point.soft_l1, point.hard_iou,
                           point.hard_l1};
  return std::abs(values[index]);
}

std::vector<double> log_spaced(double low, double high, int count) {
  if (!(low > 0) || !(high > low) || count < 2) {
    throw Error("log-spaced values need 0 < low < high and at least 2 of them");
  }
  std::vector<double> values;
  for (int i = 0; i < count; ++i) {
    values.push_back(std::pow(10.0, std::log10(low) + (std::log10(high) - std::log10(low)) *
                                                          double(i) / double(count - 1)));
  }
  return values;
}

LossFit fit_log_log(const std::string& loss, const std::vector<double>& x,
                    const std::vector<double>& y) {
  LossFit fit;
  fit.loss = loss;
  double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    if (!(x[i] > 0) || !(y[i] > 0) || !std::isfinite(x[i]) || !std::isfinite(y[i])) {
      ++fit.dropped;
      continue;
    }
    const double lx = std::log10(x[i]), ly = std::log10(y[i]);
    sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly, syy += ly * ly;
    ++fit.points;
  }
  const double n = fit.points;
  const double var_x = sxx - sx * sx / n, var_y = syy - sy * sy / n, cov = sxy - sx * sy / n;
  if (fit.points >= 2 && var_x > 0) {
    fit.slope = cov / var_x;
    fit.intercept = (sy - fit.slope * sx) / n;
    fit.r_squared = var_y > 0 ? cov * cov / (var_x * var_y) : 1;
  }
  return fit;
}

SensitivityStudy run_sensitivity_study(prior::Generator& generator,
                                       const SensitivityOptions& options,
                                       const std::function<void(int, int)>& progress) {
  if (options.samples < 1) throw Error("the sensitivity study needs at least 1 sample");
  const auto start = std::chrono::steady_clock::now();
  SensitivityStudy study;
  study.etas = options.etas.empty()
                   ? log_spaced(kSensitivityEtaLow, kSensitivityEtaHigh, kDefaultEtaCount)
                   : options.etas;
  for (const double eta : study.etas) {
    if (!(eta > 0)) throw Error("every η of the sensitivity study must be > 0");
  }
  const prior::GeneratorConfig& config = generator.config();
  const int dim = config.latent_dim, count = int(study.etas.size()) + 1;
  const nn::Tensor origins =
      prior::sample_latent(options.samples, dim, options.seed, options.truncation);
  std::mt19937_64 rng(options.seed ^ 0x9e3779b97f4a7c15ull);
  std::normal_distribution<float> normal;

  const Mesh sphere = make_template_sphere(config.template_rings);
  const MeshArrays mesh = extract_mesh_arrays(sphere);
  std::optional<MeshMapDecoder> decoder;
  render::RenderSettings settings;
  settings.width = settings.height = options.size;
  settings.threads = options.threads;
  render::Renderer renderer(settings);
  PlanarMap white(1, 1, 1);
  white.values.setOnes();
  const WeakPerspectiveCamera<float> camera = render::turntable_views(1)[0].camera;
  metrics::SurfaceComparisonOptions surface;
  surface.samples = options.surface_samples;
  surface.seed = options.seed;
  surface.thresholds = {};

  for (int s = 0; s < options.samples; ++s) {
    Eigen::VectorXf direction(dim);
    for (int d = 0; d < dim; ++d) direction[d] = normal(rng);
    direction.normalize();
    nn::Tensor z(nn::Shape{count, dim, 1, 1});
    for (int k = 0; k < count; ++k) {
      const double eta = k == 0 ? 0.0 : study.etas[size_t(k - 1)];
      for (int d = 0; d < dim; ++d) {
        z.sample(k)[d] = origins.sample(s)[d] + float(eta) * direction[d];
      }
    }
    std::vector<std::int64_t> classes;
    if (config.class_count > 0) classes.assign(size_t(count), s % config.class_count);
    const nn::Tensor& maps = generator.forward_mesh(z, classes);
    if (!decoder) decoder.emplace(sphere, maps.w(), maps.h());
    std::vector<MatrixX3fR> shapes;
    for (int k = 0; k < count; ++k) {
      PlanarMap map(maps.c(), maps.h(), maps.w());
      map.values = Eigen::Map<const Eigen::VectorXf>(maps.sample(k), maps.sample_size());
      shapes.push_back(decoder->vertices(map));
    }
    const MatrixX3fR original_ndc = project(camera, shapes[0]);
    const render::RenderResult& original = renderer.render(original_ndc, mesh, white);
    const Image target = original.hard_mask;
    loss::ChamferMask chamfer(target, options.threads);
    const MaskLosses floor = mask_losses(chamfer, original_ndc, original, target);
    for (int k = 1; k < count; ++k) {
      const MatrixX3fR ndc = project(camera, shapes[size_t(k)]);
      const render::RenderResult& jittered = renderer.render(ndc, mesh, white);
      const MaskLosses value = mask_losses(chamfer, ndc, jittered, target);
      SensitivityPoint point;
      point.sample = s;
      point.eta = study.etas[size_t(k - 1)];
      point.chamfer_3d =
          metrics::compare_surfaces(shapes[size_t(k)], mesh.faces, shapes[0], mesh.faces, surface)
              .chamfer_l2;
      point.chamfer_mask = value.chamfer_mask - floor.chamfer_mask;
      point.soft_iou = value.soft_iou - floor.soft_iou;
      point.soft_l1 = value.soft_l1 - floor.soft_l1;
      point.hard_iou = value.hard_iou;
      point.hard_l1 = value.hard_l1;
      study.points.push_back(point);
    }
    if (progress) progress(s + 1, options.samples);
  }
  std::vector<double> x;
  for (const SensitivityPoint& p : study.points) x.push_back(p.chamfer_3d);
  for (size_t l = 0; l < kSensitivityLosses.size(); ++l) {
    std::vector<double> y;
    for (const SensitivityPoint& p : study.points) y.push_back(sensitivity_loss(p, l));
    study.fits.push_back(fit_log_log(kSensitivityLosses[l], x, y));
  }
  study.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return study;
}

}  // namespace meshinv::evaluation
