#pragma once
// Batch normalisation over N, H, W per channel (PyTorch's BatchNorm2d / BatchNorm1d with
// h = w = 1): batch statistics in training (and a running-statistics update with momentum),
// running statistics at inference. Optional per-channel affine weight and bias.
// With a communicator, the batch is the union of every rank's (data-parallel training, issue 21):
// the statistics' sums in forward and the gradient sums in backward are summed over the ranks.
#include <vector>

#include "core/nn/tensor.h"
#include "core/scaleout/communicator.h"

namespace meshinv::nn {

// PyTorch's defaults, which the reference keeps (method-reference §2.1, §9).
inline constexpr float kBatchNormEpsilon = 1e-5f;
inline constexpr float kBatchNormMomentum = 0.1f;

class BatchNorm {
 public:
  // Buffers are `<name>.running_mean` (0) and `<name>.running_var` (1); with `affine`, the
  // parameters `<name>.weight` (1) and `<name>.bias` (0).
  BatchNorm(const std::string& name, int channels, bool affine);

  // x: N × C × H × W → y (same shape). In training, normalises with the batch mean and biased
  // variance and moves the running statistics towards the batch's (unbiased variance, as
  // PyTorch). Caches what backward needs.
  void forward(const Tensor& x, Tensor& y);
  // Input gradient for dy; with `weight_gradients` and affine, adds dL/dweight, dL/dbias. In
  // training the gradient flows through the batch statistics.
  void backward(const Tensor& dy, Tensor& dx, bool weight_gradients);

  // For an inference-mode forward that the layer producing x fuses into its store
  // (WinogradEpilogue; no affine part): records what forward() would for an x of `shape`, so
  // backward() and inverse_std() work as after it, and returns x̂'s tensor for the producer to
  // write.
  Tensor& begin_fused_forward(const Shape& shape);
  // The normalised input x̂ of the last forward (before the affine part).
  const Tensor& normalized() const { return normalized_; }
  int channels() const { return channels_; }
  // Whether the last forward normalised with batch statistics, and its per-channel 1/σ.
  bool forward_was_training() const { return forward_was_training_; }
  const Eigen::VectorXf& inverse_std() const { return inverse_std_; }
  std::vector<Parameter*> parameters();

  bool training = false;
  // The ranks that share the batch in training; null: this process's batch alone.
  scaleout::Communicator* communicator = nullptr;
  Tensor running_mean, running_var;  // C × 1 × 1 × 1
  std::string running_mean_name, running_var_name;
  Parameter weight, bias;

 private:
  int channels_;
  bool affine_;
  bool forward_was_training_ = false;
  Tensor normalized_;
  Eigen::VectorXf inverse_std_;  // per channel, of the statistics the last forward used
  double count_ = 0;             // values per channel in the last training forward, every rank's

  Eigen::VectorXf running_inverse_std() const;
  // Per channel Σ x, or Σ (x − shift)² with a shift, over this rank's batch.
  Eigen::VectorXd channel_sums(const Tensor& x, const Eigen::VectorXd* shift) const;
  void sum_over_ranks(Eigen::VectorXd& sums) const;
};

}  // namespace meshinv::nn
