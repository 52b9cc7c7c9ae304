#pragma once
// Adam (torch.optim.Adam, same update and bias correction) over a set of parameters; the
// moments live here, the gradients in the parameters.
#include <vector>

#include "core/nn/tensor.h"

namespace meshinv::nn {

struct AdamOptions {
  float learning_rate = 1e-3f;
  float beta1 = 0.9f, beta2 = 0.999f;  // the GAN uses (0, 0.9), method-reference §7
  float epsilon = 1e-8f;
};

class Adam {
 public:
  Adam(std::vector<Parameter*> parameters, const AdamOptions& options);

  // One update of every parameter from its gradient:
  // m ← β1·m + (1−β1)·g, v ← β2·v + (1−β2)·g², p ← p − lr/(1−β1ᵗ) · m / (√v/√(1−β2ᵗ) + ε).
  void step();
  // Zeroes every parameter's gradient.
  void zero_gradients();

  AdamOptions options;
  int steps() const { return steps_; }

  // The moments, one vector per parameter in the constructor's order (for checkpoints).
  const std::vector<Eigen::VectorXf>& first_moments() const { return first_; }
  const std::vector<Eigen::VectorXf>& second_moments() const { return second_; }
  // Continues from a checkpoint: the step count and both moments. Throws meshinv::Error unless
  // the moments have one vector per parameter, sized like it.
  void restore(int steps, std::vector<Eigen::VectorXf> first, std::vector<Eigen::VectorXf> second);

 private:
  std::vector<Parameter*> parameters_;
  std::vector<Eigen::VectorXf> first_, second_;
  int steps_ = 0;
};

}  // namespace meshinv::nn
