#pragma once
// The frozen feature extractor of the feature-level Chamfer texture loss (method-reference §5.3):
// VGG-19 `features[0..11]` up to relu3_1 (conv 3→64, relu, conv 64→64, relu, max-pool, conv
// 64→128, relu, conv 128→128, relu, max-pool, conv 128→256, relu; 3 × 3 kernels, padding 1), on
// the ImageNet-normalised image multiplied by the mask: x = ((I/2 + 1/2) − mean)/std · M.
// Output: 256 × H/4 × W/4. The backward pass gives the gradient w.r.t. the image (the mask is a
// constant, as the hard mask is in the reference).
//
// Weights come from a safetensors file that tools/convert_vgg.py writes from the standard
// torchvision `vgg19` state dict (names `features.N.weight` / `features.N.bias`). None are
// shipped; without them the inversion runs with the feature term off.
#include <array>
#include <string>

#include "core/nn/conv2d.h"
#include "core/nn/pooling.h"
#include "core/nn/tensor.h"
#include "geometry/image_io.h"
#include "geometry/planar_map.h"

namespace meshinv::loss {

// torchvision's ImageNet statistics (MI lib/utils/vgg_feat.py, method-reference §5.3).
inline constexpr std::array<float, 3> kImageNetMean = {0.485f, 0.456f, 0.406f};
inline constexpr std::array<float, 3> kImageNetStd = {0.229f, 0.224f, 0.225f};
// The `architecture` metadata of the converted file.
inline constexpr const char* kVggArchitecture = "vgg19_features_relu3_1";

class VggFeatures {
 public:
  // Zero weights; load() or set the convolutions' parameters.
  VggFeatures();
  // Reads the five convolutions from a converted file. Throws meshinv::Error naming the file and
  // the tensor for a missing file, a wrong architecture, a missing, misshaped, non-finite or
  // unexpected tensor.
  explicit VggFeatures(const std::string& path);

  // relu3_1 features (256 × ⌊H/4⌋ × ⌊W/4⌋) of `image` (H × W × 3, in [−1, 1]) under `mask`
  // (H × W × ≥1, channel 0). Keeps what backward() needs; `image` and `mask` are copied.
  const PlanarMap& forward(const Image& image, const Image& mask);
  // d⟨features, feature_gradient⟩ / d image (H × W × 3) for the last forward().
  const Image& backward(const PlanarMap& feature_gradient);

  // The convolutions in order: features.0, .2, .5, .7, .10.
  std::array<nn::Conv2d, 5>& convolutions() { return conv_; }

 private:
  std::array<nn::Conv2d, 5> conv_;
  nn::MaxPool2x2 pool1_, pool2_;
  nn::Tensor input_;
  // Per convolution k: its output (pre-activation) and the ReLU's output.
  std::array<nn::Tensor, 5> pre_, post_;
  nn::Tensor pooled1_, pooled2_;
  nn::Tensor gradient_a_, gradient_b_;
  Image mask_;
  PlanarMap features_;
  Image image_gradient_;
};

}  // namespace meshinv::loss
