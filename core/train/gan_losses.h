#pragma once
// The adversarial losses of the GAN pre-training, each with its gradient w.r.t. the
// discriminator output it reads:
// - UV discriminators, hinge with α-masked means (method-reference §2.2):
//     D: mean_mask(relu(1 − D_real)) + mean_mask(relu(1 + D_fake)),  G: −mean_mask(D_fake),
//   mean_mask(x, m) = per sample Σ(x·m)/Σm, averaged over the samples. A sample whose mask is
//   all zero has no defined mean (the NaN of convmesh#3); it is left out of the average.
// - PatchGAN, LSGAN (§2.3): mean((D − label)²) over all cells, labels 1 (real) / 0 (fake).
#include "core/nn/tensor.h"

namespace meshinv::train {

enum class HingeTarget {
  real,       // relu(1 − D), the discriminator on real samples
  fake,       // relu(1 + D), the discriminator on generated samples
  generator,  // −D, the generator's loss
};

// The masked hinge term of `output` (N × 1 × h × w) under `mask` (same shape, ≥ 0); writes its
// gradient w.r.t. `output` into `gradient` (same shape).
double masked_hinge_loss(const nn::Tensor& output, const nn::Tensor& mask, HingeTarget target,
                         nn::Tensor& gradient);

// mean((output − label)²) and its gradient w.r.t. `output`.
double least_squares_loss(const nn::Tensor& output, float label, nn::Tensor& gradient);

}  // namespace meshinv::train
