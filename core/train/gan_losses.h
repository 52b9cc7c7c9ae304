#pragma once
// The adversarial losses of the GAN pre-training, each with its gradient w.r.t. the
// discriminator output it reads:
// - UV discriminators, hinge with α-masked means (method-reference §2.2):
//     D: mean_mask(relu(1 − D_real)) + mean_mask(relu(1 + D_fake)),  G: −mean_mask(D_fake),
//   mean_mask(x, m) = per sample Σ(x·m)/Σm, averaged over the samples. A sample whose mask is
//   all zero has no defined mean (the NaN of convmesh#3); it is left out of the average.
// - PatchGAN, LSGAN (§2.3): mean((D − label)²) over all cells, labels 1 (real) / 0 (fake).
// In data-parallel training (issue 21) each rank holds a share of the batch: the means divide by
// the whole batch's counts, so the ranks' losses and gradients add up to the whole batch's.
#include "core/nn/tensor.h"

namespace meshinv::train {

enum class HingeTarget {
  real,       // relu(1 − D), the discriminator on real samples
  fake,       // relu(1 + D), the discriminator on generated samples
  generator,  // −D, the generator's loss
};

// The samples of `mask` (N × 1 × h × w) whose mask is not all zero.
int samples_with_mask(const nn::Tensor& mask);

// The masked hinge term of `output` (N × 1 × h × w) under `mask` (same shape, ≥ 0), averaged over
// `masked_samples`, the samples with a mask in the whole batch (samples_with_mask, summed over
// the ranks); writes its gradient w.r.t. `output` into `gradient` (same shape).
double masked_hinge_loss(const nn::Tensor& output, const nn::Tensor& mask, HingeTarget target,
                         int masked_samples, nn::Tensor& gradient);

// mean((output − label)²) over the cells of a whole batch of `batch_samples` samples (output holds
// some of them) and its gradient w.r.t. `output`.
double least_squares_loss(const nn::Tensor& output, float label, int batch_samples,
                          nn::Tensor& gradient);

}  // namespace meshinv::train
