#pragma once
// The L1 texture loss of the paper's ablation (Table 4), the baseline of the Chamfer texture
// loss: a pixel-aligned comparison inside the target mask M (H × W × ≥1, channel 0, a weight),
//   L = Σ_p M_p Σ_c |I_p,c − T_p,c| / (C · Σ_p M_p),
// i.e. the mean absolute difference over the target's pixels and channels for a 0/1 mask. The
// paper does not pin the masking; comparing only where the object should be leaves the rendered
// silhouette to the mask term, as the Chamfer texture loss does. Gradient w.r.t. the render I.
#include "core/loss/image_loss_value.h"

namespace meshinv::loss {

// `rendered` and `target` are H × W × C in the same value range. Throws meshinv::Error on
// mismatched sizes; an empty target mask gives kEmptyInputLoss, a zero gradient and a warning.
ImageLossValue l1_texture_loss(const Image& rendered, const Image& target,
                               const Image& target_mask);

}  // namespace meshinv::loss
