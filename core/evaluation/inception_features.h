#pragma once
// The feature extractor of FID (method-reference §8): torchvision's `inception_v3` up to pool3,
// 2048 values per image, evaluated the way the reference's FID code (pytorch-fid's InceptionV3
// block wrapper, `use_fid_inception=False`) evaluates it:
//   RGB in [0, 1] → bilinear resize to 299 × 299 (F.interpolate, align_corners=False, no
//   antialiasing) → 2x − 1 → Conv2d_1a … Conv2d_2b, max-pool 3/2, Conv2d_3b, Conv2d_4a,
//   max-pool 3/2, Mixed_5b … Mixed_7c → global average pool.
// The wrapper calls the blocks directly, so Inception3's own `transform_input` (the re-scaling
// from ImageNet statistics that `inception_v3(pretrained=True)` switches on) is not applied, and
// neither is it here. These are torchvision's ImageNet weights, not the TF-FID port.
//
// Every BasicConv2d (convolution without bias, BatchNorm2d with ε = 1e-3, ReLU) runs as one
// convolution with the eval-mode batch norm folded into its weights and bias:
//   W' = W·γ/√(σ² + ε), b' = β − μ·γ/√(σ² + ε).
// Weights come from a safetensors file that tools/convert_inception.py writes from the standard
// torchvision state dict (its names, `Mixed_6b.branch7x7_2.conv.weight`, …); none are shipped
// (docs/evaluation.md: FID is skipped without them).
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "geometry/image.h"

namespace meshinv::evaluation {

inline constexpr int kInceptionInputSize = 299;     // method-reference §8
inline constexpr int kInceptionFeatureSize = 2048;  // pool3 of Mixed_7c
// The `architecture` metadata of the converted file.
inline constexpr const char* kInceptionArchitecture = "torchvision_inception_v3_pool3";
// torchvision's BasicConv2d: BatchNorm2d(out, eps=0.001).
inline constexpr double kInceptionBatchNormEpsilon = 1e-3;
// Below this input side torchvision's Inception-v3 has no valid Mixed_7a output.
inline constexpr int kInceptionMinimumInputSize = 75;

class InceptionFeatures {
 public:
  // Reads a converted file and folds its batch norms. Throws meshinv::Error naming the file and
  // the tensor for a missing file, a wrong architecture, a missing, misshaped, non-finite or
  // unexpected tensor. `input_size` is the side images are resized to: 299 (the reference); the
  // parity test uses a smaller one to stay fast.
  explicit InceptionFeatures(const std::string& path, int input_size = kInceptionInputSize);
  ~InceptionFeatures();
  InceptionFeatures(InceptionFeatures&&) noexcept;
  InceptionFeatures& operator=(InceptionFeatures&&) noexcept;

  // Pool3 features, one row of 2048 per image, of RGB (≥ 3 channels, the first 3 used) images in
  // [0, 1], each of any size. Runs `batch` images at a time (memory: about 45 MB per image at
  // 299²).
  Eigen::MatrixXf features(const std::vector<Image>& images, int batch = 4);

  int input_size() const { return input_size_; }

 private:
  struct Network;
  std::unique_ptr<Network> network_;
  int input_size_;
};

// PyTorch's F.interpolate(mode='bilinear', align_corners=False) without antialiasing: a source
// position (d + ½)·in/out − ½, clamped at 0, between its two neighbours (the last one repeated
// at the far border). Writes `image`'s first 3 channels, resized to size × size, ·2 − 1, into
// `planes` (3 × size × size, row-major per channel).
void inception_input(const Image& image, int size, float* planes);

}  // namespace meshinv::evaluation
