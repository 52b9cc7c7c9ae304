#pragma once
// Spectral normalisation of a weight (torch.nn.utils.spectral_norm): W = W_orig / σ with
// σ = uᵀ·(W_orig·v), W_orig flattened to out × (in·kh·kw) (method-reference §9).
// - Inference folds the *stored* u and v, without power iteration: exactly PyTorch's eval mode,
//   and what the EMA generator's averaged u, v require.
// - Training first runs one power iteration (v = n(W_origᵀu), u = n(W_orig·v), n(x) =
//   x / max(‖x‖, 1e-12)), as PyTorch does per training forward.
// The gradient treats u and v as constants, as PyTorch does (they are computed without grad).
#include "core/nn/tensor.h"

namespace meshinv::nn {

inline constexpr float kSpectralNormEpsilon = 1e-12f;  // PyTorch's default `eps`

class SpectralNorm {
 public:
  // `weight_orig` shaped like the layer's weight; u: out entries, v: in·kh·kw entries. Names:
  // `<name>.weight_orig`, `<name>.weight_u`, `<name>.weight_v`.
  SpectralNorm(const std::string& name, const Shape& weight_shape);

  // Writes W_orig/σ into `weight` (the layer's weight, same shape). In training, updates u and v
  // by one power iteration first.
  void normalize(Tensor& weight, bool training);
  // Adds dL/dW_orig = G/σ − (⟨G, W_orig⟩/σ²)·u·vᵀ to weight_orig's gradient, for G = dL/dW.
  void backward(const Tensor& weight_gradient);

  float sigma() const { return sigma_; }

  Parameter weight_orig;
  Tensor u, v;  // out × 1 × 1 × 1, (in·kh·kw) × 1 × 1 × 1
  std::string u_name, v_name;

 private:
  float sigma_ = 1.0f;
};

}  // namespace meshinv::nn
