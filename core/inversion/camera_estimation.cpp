#include "core/inversion/camera_estimation.h"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#include "core/nn/adam.h"
#include "core/render/turntable.h"
#include "geometry/error.h"

namespace meshinv::inversion {
namespace {

struct Box {
  Eigen::Vector2d low, high;
  Eigen::Vector2d centre() const { return 0.5 * (low + high); }
  Eigen::Vector2d size() const { return high - low; }
};

template <class Matrix>
Box box_of(const Matrix& xy) {
  Box box;
  box.low = xy.leftCols(2).colwise().minCoeff().transpose().template cast<double>();
  box.high = xy.leftCols(2).colwise().maxCoeff().transpose().template cast<double>();
  return box;
}

Eigen::Vector4f compose(const Eigen::Vector4f& a, const Eigen::Vector4f& b) {
  const Eigen::Quaternionf q =
      Eigen::Quaternionf(a[0], a[1], a[2], a[3]) * Eigen::Quaternionf(b[0], b[1], b[2], b[3]);
  return {q.w(), q.x(), q.y(), q.z()};
}

Eigen::Vector4f about_x(float degrees) {
  const float half = degrees * float(M_PI) / 360.0f;
  return {std::cos(half), std::sin(half), 0, 0};
}

using Vector7Map = Eigen::Map<Eigen::Matrix<float, 7, 1>>;

// Adam on [s, tx, ty, q] with the mask loss alone.
double refine(const MatrixX3fR& shape, loss::ChamferMask& mask_loss, int iterations,
              float learning_rate, QuaternionMode mode, WeakPerspectiveCamera<float>& camera) {
  nn::Parameter parameters;
  parameters.resize({1, 7, 1, 1});
  Vector7Map(parameters.value.data()) = camera.to_vector();
  nn::AdamOptions adam_options;
  adam_options.learning_rate = learning_rate;
  adam_options.beta1 = kAdamBeta1;
  adam_options.beta2 = kAdamBeta2;
  nn::Adam adam({&parameters}, adam_options);
  double best = mask_loss.evaluate(project(camera, shape, mode)).value;
  WeakPerspectiveCamera<float> best_camera = camera;
  for (int i = 0; i < iterations; ++i) {
    const WeakPerspectiveCamera<float> current =
        WeakPerspectiveCamera<float>::from_vector(Vector7Map(parameters.value.data()));
    const loss::ChamferMaskValue& value = mask_loss.evaluate(project(current, shape, mode));
    if (!std::isfinite(value.value)) break;
    if (value.value < best) best = value.value, best_camera = current;
    Vector7Map(parameters.gradient.data()) =
        project_backward(current, shape, value.gradient, mode).camera;
    adam.step();
    if (!parameters.value.flat().allFinite()) break;
  }
  const WeakPerspectiveCamera<float> last =
      WeakPerspectiveCamera<float>::from_vector(Vector7Map(parameters.value.data()));
  if (parameters.value.flat().allFinite()) {
    const MatrixX3fR ndc = project(last, shape, mode);
    if (ndc.allFinite()) {
      const double v = mask_loss.evaluate(ndc).value;
      if (v < best) best = v, best_camera = last;
    }
  }
  camera = best_camera;
  return best;
}

}  // namespace

CameraEstimate estimate_camera(const MatrixX3fR& shape, loss::ChamferMask& mask_loss,
                               const CameraSearchOptions& options, QuaternionMode mode) {
  if (options.azimuths < 1 || options.elevations_degrees.empty() || options.scale_factors.empty()) {
    throw Error("camera search needs at least one azimuth, elevation and scale factor");
  }
  if (mask_loss.target().rows() == 0) throw Error("camera search: the target mask is empty");
  const Box target = box_of(mask_loss.target());
  CameraEstimate estimate;
  estimate.search_loss = std::numeric_limits<double>::infinity();
  for (const render::TurntableView& view : render::turntable_views(options.azimuths)) {
    for (const float elevation : options.elevations_degrees) {
      WeakPerspectiveCamera<float> unit;
      unit.quaternion = compose(about_x(elevation), view.camera.quaternion);
      const Box projected = box_of(project(unit, shape, mode));
      const Eigen::Vector2d extent = projected.size().cwiseMax(1e-6);
      const double fit = 0.5 * (target.size().x() / extent.x() + target.size().y() / extent.y());
      for (const float factor : options.scale_factors) {
        WeakPerspectiveCamera<float> camera = unit;
        camera.scale = float(fit * factor);
        // NDC = (s·p_x + tx, s·p_y − ty) for p the unit-scale, untranslated projection.
        const Eigen::Vector2d centre = camera.scale * projected.centre();
        camera.tx = float(target.centre().x() - centre.x());
        camera.ty = float(centre.y() - target.centre().y());
        const double value = mask_loss.evaluate(project(camera, shape, mode)).value;
        ++estimate.hypotheses;
        if (value < estimate.search_loss) estimate.search_loss = value, estimate.camera = camera;
      }
    }
  }
  estimate.refined_loss = refine(shape, mask_loss, options.refine_iterations,
                                 options.refine_learning_rate, mode, estimate.camera);
  return estimate;
}

}  // namespace meshinv::inversion
