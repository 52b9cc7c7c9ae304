#pragma once
// The sensitivity study of the paper's Appendix C: how each 2D mask loss follows the 3D error as
// a shape drifts. For each of `samples` latent codes z0 ~ N(0, I) (class s mod classes for a
// class-conditional model) and a unit direction n ~ N(0, I)/|·| of its own, the generator's shape
// at z0 + η·n, for η log-spaced in [1e-6, 1e-1], is compared with the shape at z0:
//   3D: the symmetric surface Chamfer-L2 (geometry/metrics/surface_chamfer.h) of the two meshes;
//   2D: each mask loss of the jittered render against the original's hard mask as the target, at
//       one camera (the evaluation turntable's first view, §8):
//       - as the inversion uses them: Chamfer mask (§5.1, of all projected vertices), 1 − soft
//         IoU and L1 of the soft silhouette (the ablation baselines). The original's own value is
//         not 0 (vertices are not pixels, a soft silhouette is not a hard one) and a small jitter
//         can lower it as well as raise it, so the change |L(jittered) − L(original)| is what is
//         fitted (the signed change is kept in the points);
//       - of the hard masks: 1 − IoU and L1 of the hard render, which are exactly 0 at η = 0 and
//         stay 0 until a pixel centre changes side (the quantisation the paper points at).
// Then per loss a least-squares line log10 |ΔL| = slope·log10 Chamfer3D + intercept over the
// points where both are > 0 (the others are counted as dropped).
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/prior/generator.h"

namespace meshinv::evaluation {

inline constexpr double kSensitivityEtaLow = 1e-6, kSensitivityEtaHigh = 1e-1;  // Appendix C

struct SensitivityOptions {
  int samples = 100;         // Appendix C
  std::vector<double> etas;  // empty: 11 values, two per decade from 1e-6 to 1e-1
  std::uint64_t seed = 0;
  int size = 256;              // render side in pixels
  int surface_samples = 4000;  // per mesh, for the 3D Chamfer
  int threads = 0;
  std::optional<float> truncation;  // of z0 (prior::sample_latent)
};

// The fitted losses, in SensitivityStudy::fits order.
inline const std::vector<std::string> kSensitivityLosses = {"chamfer_mask", "soft_iou", "soft_l1",
                                                            "hard_iou", "hard_l1"};

// The value of loss `index` (kSensitivityLosses order) of a point, as fitted (the magnitude).
struct SensitivityPoint;
double sensitivity_loss(const SensitivityPoint& point, size_t index);

struct SensitivityPoint {
  int sample = 0;
  double eta = 0;
  double chamfer_3d = 0;
  // Signed changes L(jittered) − L(original) of the losses as the inversion uses them.
  double chamfer_mask = 0, soft_iou = 0, soft_l1 = 0;
  double hard_iou = 0, hard_l1 = 0;  // of the hard masks (0 for the original)
};

struct LossFit {
  std::string loss;
  double slope = 0, intercept = 0, r_squared = 0;
  int points = 0, dropped = 0;
};

struct SensitivityStudy {
  std::vector<double> etas;
  std::vector<SensitivityPoint> points;
  std::vector<LossFit> fits;  // in kSensitivityLosses order
  double seconds = 0;
};

// η values: `count` log-spaced from `low` to `high` (both included). Throws meshinv::Error unless
// 0 < low < high and count ≥ 2.
std::vector<double> log_spaced(double low, double high, int count);

// Least-squares line through (log10 x, log10 y) over the pairs with x, y > 0.
LossFit fit_log_log(const std::string& loss, const std::vector<double>& x,
                    const std::vector<double>& y);

// `progress(done, total)` after each sample. Throws meshinv::Error for samples < 1 or a
// non-positive η.
SensitivityStudy run_sensitivity_study(prior::Generator& generator,
                                       const SensitivityOptions& options,
                                       const std::function<void(int, int)>& progress = {});

}  // namespace meshinv::evaluation
