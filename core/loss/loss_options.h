#pragma once
// Which inversion loss terms are on, their weights, and the Chamfer texture parameters, with the
// reference code's defaults (method-reference §5; the paper's text differs, see §5 and §11.9).
#include <cstdint>
#include <string>

namespace meshinv::loss {

// Weights of the total inversion loss L = 10·L_mask + 1·L_pix + 0.04·L_feat + 0.05·L_z
// (+ 5e-5·L_flat when smoothness is on) (method-reference §5, §5.4, §5.5).
inline constexpr double kChamferMaskWeight = 10.0;
inline constexpr double kChamferTexturePixelWeight = 1.0;
inline constexpr double kChamferTextureFeatureWeight = 0.04;
inline constexpr double kLatentWeight = 0.05;
inline constexpr double kSmoothnessWeight = 5e-5;
// Ours (issue 19): the weight of the pixel term's reverse direction, photo → render (every photo
// colour near some rendered colour), when it is on; the reference has none.
inline constexpr double kChamferTexturePixelReverseWeight = 1.0;

// Chamfer texture parameters (method-reference §5.2): xy_threshold, xy_k, rgb_eps, and at most
// this many randomly drawn points per side.
inline constexpr double kSpatialThreshold = 0.16;
inline constexpr double kSpatialSlope = 1.0;
inline constexpr double kAttributeOffset = 1.0;
inline constexpr int kChamferResolution = 8192;

// A pixel whose mask value exceeds this becomes a Chamfer point (mask2proj, method-reference §5).
inline constexpr float kPointMaskThreshold = 0.9f;
// A feature cell is foreground when the average-pooled mask reaches this (subpool_threshold,
// method-reference §5.3).
inline constexpr float kFeatureMaskThreshold = 0.5f;

// What a loss reports when it has nothing to compare (nothing rendered, empty target mask): far
// above any value the Chamfer terms can take for points in the NDC square (≤ 16 for the mask,
// ≤ (0.8976 + 8)·(12 + 1) for colours in [−1, 1]), so that initialisation never picks such a
// candidate. The gradient is then zero and the result carries a warning.
inline constexpr double kEmptyInputLoss = 1e4;

struct LossTerm {
  bool enabled = true;
  double weight = 1.0;
};

struct ChamferTextureSettings {
  double spatial_threshold = kSpatialThreshold;  // NDC distance below which w_xy = 1
  double spatial_slope = kSpatialSlope;          // k in w_xy = max(eps + k·D_p, 1)
  double attribute_offset = kAttributeOffset;    // ε_a in w_xy·(D_c + ε_a)
  int resolution = kChamferResolution;           // points drawn per side at most
  int threads = 0;                               // 0: OpenMP's default

  // eps = 1 − (2·k·threshold)², 0.8976 by default (method-reference §5.2).
  double spatial_offset() const {
    const double r = 2 * spatial_slope * spatial_threshold;
    return 1 - r * r;
  }
};

// The terms of the inversion objective. The defaults are the reference code's: the three Chamfer
// terms and the latent term on, smoothness off; the ablation baselines (paper Table 4) and our
// reverse pixel direction are off.
// Every enabled term is added: a baseline *replaces* a Chamfer term when that one is switched
// off (the paper's ablation, see select_mask_loss / select_texture_loss), and the soft IoU next
// to the Chamfer mask term is the optional silhouette term (ours, issue 6).
struct LossOptions {
  LossTerm chamfer_mask{true, kChamferMaskWeight};
  LossTerm chamfer_texture_pixel{true, kChamferTexturePixelWeight};
  // Ours, off by default (it lost on mask IoU in docs/reconstruction.md's measurement): the
  // photo → render direction of the pixel term, with the same points and costs; part of that
  // term, so off with it (the L1 ablation).
  LossTerm chamfer_texture_pixel_reverse{false, kChamferTexturePixelReverseWeight};
  LossTerm chamfer_texture_feature{true, kChamferTextureFeatureWeight};
  LossTerm latent{true, kLatentWeight};
  LossTerm smoothness{false, kSmoothnessWeight};
  // The paper gives no weights for its baselines: by default each has the weight of the term it
  // replaces.
  LossTerm iou_mask{false, kChamferMaskWeight};            // 1 − soft IoU of the soft silhouette
  LossTerm l1_mask{false, kChamferMaskWeight};             // mean |soft silhouette − target mask|
  LossTerm l1_texture{false, kChamferTexturePixelWeight};  // mean |rendered − target| in the mask
  ChamferTextureSettings chamfer_texture;
  std::uint64_t seed = 1234;  // of the Chamfer texture subsampling (torch.manual_seed(1234), §6)
};

// The mask loss of the paper's Table 4 ablation: the reference's Chamfer mask loss (§5.1), or one
// of its baselines on the soft silhouette.
enum class MaskLoss { chamfer, iou, l1 };
// The texture loss of the ablation: the reference's pixel-level Chamfer texture loss (§5.2), or
// the pixel-aligned L1 baseline.
enum class TextureLoss { chamfer, l1 };

// Switches on `loss` with `weight` and the other mask terms off (the soft IoU too: as the
// additional silhouette term it goes with the Chamfer or L1 mask loss and is set afterwards).
void select_mask_loss(LossOptions& options, MaskLoss loss, double weight);
void select_texture_loss(LossOptions& options, TextureLoss loss, double weight);

// "chamfer" | "iou" | "l1" (mask), "chamfer" | "l1" (texture); throws meshinv::Error quoting the
// text otherwise.
MaskLoss parse_mask_loss(const std::string& text);
TextureLoss parse_texture_loss(const std::string& text);
const char* to_string(MaskLoss loss);
const char* to_string(TextureLoss loss);

// Throws meshinv::Error naming the option when a weight is negative or not finite, the resolution
// is below 1, or the spatial parameters are negative.
void validate(const LossOptions& options);

}  // namespace meshinv::loss
