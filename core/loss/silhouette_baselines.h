#pragma once
// Silhouette losses of the paper's ablation (Table 4), the baselines of the Chamfer mask loss, on
// the renderer's soft silhouette S (H × W × 1) against the target mask M (H × W × ≥1, channel 0):
//   IoU loss: 1 − Σ S·M / Σ (S + M − S·M)   (the soft IoU of SoftRas / CMR);
//   L1 loss:  mean_pixels |S − M|.
// Gradients are w.r.t. S (Renderer::backward's soft-mask gradient). An empty render is a valid
// input (IoU 0, a gradient towards M); an empty target mask gives kEmptyInputLoss, a zero gradient
// and a warning, as the Chamfer losses do.
#include "core/loss/image_loss_value.h"

namespace meshinv::loss {

// Throw meshinv::Error when the sizes differ or S has more than one channel.
ImageLossValue iou_mask_loss(const Image& soft_mask, const Image& target_mask);
ImageLossValue l1_mask_loss(const Image& soft_mask, const Image& target_mask);

}  // namespace meshinv::loss
