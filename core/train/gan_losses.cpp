#include "core/train/gan_losses.h"

#include "geometry/error.h"

namespace meshinv::train {

int samples_with_mask(const nn::Tensor& mask) {
  int counted = 0;
  for (int b = 0; b < mask.n(); ++b) {
    const double mask_sum =
        Eigen::Map<const Eigen::VectorXf>(mask.sample(b), mask.sample_size()).cast<double>().sum();
    if (mask_sum > 0) ++counted;
  }
  return counted;
}

double masked_hinge_loss(const nn::Tensor& output, const nn::Tensor& mask, HingeTarget target,
                         int masked_samples, nn::Tensor& gradient) {
  nn::check_shape(mask, output.shape(), "hinge loss mask");
  gradient.resize(output.shape());
  gradient.set_zero();
  const Eigen::Index cells = output.sample_size();
  const int counted = masked_samples;
  if (counted == 0) return 0.0;
  double total = 0.0;
  for (int b = 0; b < output.n(); ++b) {
    const float* d = output.sample(b);
    const float* m = mask.sample(b);
    float* g = gradient.sample(b);
    double mask_sum = 0.0;
    for (Eigen::Index i = 0; i < cells; ++i) mask_sum += m[i];
    if (!(mask_sum > 0)) continue;
    const double scale = 1.0 / (mask_sum * counted);
    double sum = 0.0;
    for (Eigen::Index i = 0; i < cells; ++i) {
      double value = 0.0, slope = 0.0;
      switch (target) {
        case HingeTarget::real:
          if (1.0 - d[i] > 0) value = 1.0 - d[i], slope = -1.0;
          break;
        case HingeTarget::fake:
          if (1.0 + d[i] > 0) value = 1.0 + d[i], slope = 1.0;
          break;
        case HingeTarget::generator:
          value = -double(d[i]), slope = -1.0;
          break;
      }
      sum += value * m[i];
      g[i] = float(slope * m[i] * scale);
    }
    total += sum * scale;
  }
  return total;
}

double least_squares_loss(const nn::Tensor& output, float label, int batch_samples,
                          nn::Tensor& gradient) {
  if (output.size() == 0) throw Error("least-squares GAN loss of an empty output");
  gradient.resize(output.shape());
  const double count = double(batch_samples) * double(output.sample_size());
  double sum = 0.0;
  for (Eigen::Index i = 0; i < output.size(); ++i) {
    const double r = double(output.data()[i]) - label;
    sum += r * r;
    gradient.data()[i] = float(2.0 * r / count);
  }
  return sum / count;
}

}  // namespace meshinv::train
