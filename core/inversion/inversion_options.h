#pragma once
// Settings of the inversion loop, with the reference code's defaults (method-reference §6).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/inversion/camera_fine_tuning.h"
#include "core/inversion/early_stop.h"
#include "core/inversion/prepare_photo.h"
#include "core/loss/loss_options.h"
#include "core/nn/precision.h"
#include "core/render/render_settings.h"
#include "geometry/camera.h"

namespace meshinv::inversion {

// method-reference §6: 500 candidates for z, 4 stages × 50 iterations, two Adam optimisers with
// betas (0, 0.99) and per-stage learning rates.
inline constexpr int kInitSamples = 500;
inline constexpr std::array<int, 4> kStageIterations = {50, 50, 50, 50};
inline constexpr std::array<float, 4> kLatentLearningRates = {1e-1f, 5e-2f, 1e-2f, 5e-3f};
inline constexpr std::array<float, 4> kPoseLearningRates = {1e-2f, 5e-3f, 1e-3f, 5e-4f};
inline constexpr float kAdamBeta1 = 0.0f, kAdamBeta2 = 0.99f;
// Ours (the issue allows it): all candidates are screened by the terms that need no texture
// (mask, latent) from the generator's mesh branch, and only this many best go on to the full
// objective; docs/reconstruction.md measures what it changes.
inline constexpr int kInitFinalists = 10;
// Upper bounds validate() puts on the counts, far above any useful setting (the reference's are
// 500 candidates and 50 iterations per stage): a mistyped count is an error, not a run that never
// ends or allocates gigabytes. Threads: beyond 256 the work is split finer than it helps, and
// OpenMP runtimes may fail to create that many (libgomp then exits the process).
inline constexpr int kMaxInitSamples = 100000;
inline constexpr int kMaxStageIterations = 10000;
inline constexpr int kMaxThreads = 256;

// The shape refinement past the prior (shape_refinement.h; ours, issue 19): after the latent
// stages, Adam fits a symmetric residual on the generator's half mesh map (z fixed, the camera
// fine-tuned) under the mask and texture terms, + smoothness, the residual's size and a soft-IoU
// silhouette term. The defaults are measured on the 12 val pictures and the sample photos
// (docs/reconstruction.md, "Shape refinement past the prior").
inline constexpr int kRefineIterations = 100;
inline constexpr double kRefineSmoothnessWeight = 1e-3;  // of L_flat (method-reference §5.5)
inline constexpr double kRefineResidualWeight = 0.1;     // of the residual's mean square
// Of 1 − soft IoU of the soft silhouette (the --silhouette-weight term): the Chamfer mask term
// alone left the silhouette short of the mask (mean input IoU 0.87 instead of 0.90).
inline constexpr double kRefineSilhouetteWeight = 1.0;
// σ of the refinement's soft silhouette, exp(−σ·d²) (d in NDC). At the reference's 7000 the soft
// edge reaches ~2 pixels out at 256² (0.65 at one pixel), so the soft IoU is best with the hard
// edge ~1 pixel inside the mask all round, which costs a long, low car 0.03–0.06 IoU; at 56000
// it is 0.03 one pixel out (measured: docs/reconstruction.md, "Shape refinement past the prior").
// The value is for the default kInversionImageSize; other sizes scale it by (size / default)², so
// that the soft edge keeps its width in pixels.
inline constexpr float kRefineSilhouetteSharpness = 56000.0f;
// The residual's Adam: the no-prior baseline's momentum (direct_fit.h says why); the camera's
// rate is the latent stages' last.
inline constexpr float kRefineLearningRate = 5e-3f;
inline constexpr float kRefinePoseLearningRate = kPoseLearningRates.back();

struct RefinementOptions {
  int iterations = kRefineIterations;  // 0: none (the paper's method)
  double smoothness_weight = kRefineSmoothnessWeight;
  double residual_weight = kRefineResidualWeight;
  double silhouette_weight = kRefineSilhouetteWeight;
  float silhouette_sharpness = kRefineSilhouetteSharpness;
  float learning_rate = kRefineLearningRate;
  float pose_learning_rate = kRefinePoseLearningRate;
};

// Camera estimation from the mask (ours: the reference takes a CMR-predicted camera, §3).
struct CameraSearchOptions {
  int azimuths = 12;  // every 30° about the canonical pose's y
  std::vector<float> elevations_degrees = {-30, 0, 30};
  std::vector<float> scale_factors = {0.9f, 1.0f, 1.1f};  // around the bounding-box fit
  int refine_iterations = 100;  // Adam steps on the camera alone, mask loss, mean shape
  float refine_learning_rate = 1e-2f;
};

struct InversionOptions {
  int image_size = kInversionImageSize;
  // σ of the renderer's soft silhouette (the silhouette terms only): the reference's DIB-R value.
  float soft_silhouette_sharpness = render::kSoftSharpness;
  int init_samples = kInitSamples;
  // Candidates scored by the full objective after the texture-free screening; 0 (or ≥
  // init_samples): every candidate by the full objective, the reference's selection.
  int init_finalists = kInitFinalists;
  // Iterations per stage; stage k uses the k-th learning rates (at most 4 stages).
  std::vector<int> iterations = {kStageIterations.begin(), kStageIterations.end()};
  // Adam learning rates per stage, at least one per stage.
  std::vector<float> latent_learning_rates = {kLatentLearningRates.begin(),
                                              kLatentLearningRates.end()};
  std::vector<float> pose_learning_rates = {kPoseLearningRates.begin(), kPoseLearningRates.end()};
  // Ends a stage (of the GAN inversion or the no-prior baseline; not the shape refinement) once
  // its loss has stopped moving (early_stop.h); off: every stage runs all its iterations, the
  // reference's schedule. On by default; direct_fit_inversion_options() turns it off.
  EarlyStopOptions early_stop{true};
  std::uint64_t seed = 1234;  // z candidates and Chamfer subsampling (torch.manual_seed(1234))
  loss::LossOptions losses;
  // The VGG-19 relu3_1 weights of the feature-level term (tools/convert_vgg.py writes them from
  // torchvision's state dict): with them and losses.chamfer_texture_feature on, the objective
  // adds 0.04·L_feat (method-reference §5.3); empty: that term is off and the result says so.
  std::string vgg_weights;
  // Reference quirks (§6, §11.3, §11.4), off by default: Adam moments and step counts carried
  // from one photo to the next (Inverter only), and the quaternion used raw, never normalised.
  bool carry_optimizer_state = false;
  QuaternionMode quaternion_mode = QuaternionMode::normalized;
  CameraSearchOptions camera_search;
  // Whether the pose optimiser runs (camera_fine_tuning.h): by default on an estimated camera and
  // off on a given one; the reference fine-tunes both (§6).
  CameraFineTuning camera_fine_tuning = CameraFineTuning::automatic;
  int threads = 0;               // renderer and losses; 0: OpenMP's default
  RefinementOptions refinement;  // GAN inversion only (Inverter)
  // The number format of the generator's products (core/nn/precision.h), resolved once when the
  // Inverter is built; GAN inversion only: the no-prior baseline has no generator (all fp32).
  nn::PrecisionRequest precision = nn::PrecisionRequest::automatic;
};

// Turns the feature-level term on with the VGG weights at `path` (read when the objective is
// built).
void use_vgg_weights(InversionOptions& options, const std::string& path);

// The pixel term's reverse direction (photo → render) at `weight`: on when > 0, off at 0.
void set_reverse_texture_weight(InversionOptions& options, double weight);

// Throws meshinv::Error naming the option for: an image size below 8, no stage or more than 4,
// a negative iteration or init-sample count, fewer learning rates than stages or one that is not
// positive and finite, refinement iterations outside [0, kMaxStageIterations], a negative or
// non-finite refinement weight, a refinement learning rate that is not positive and finite, a
// negative or non-finite early-stop tolerance, an early-stop window outside [1,
// kMaxStageIterations], or invalid loss options.
void validate(const InversionOptions& options);

// Iterations per stage from text such as "50,50,50,50": 1 to 4 comma-separated counts ≥ 0. Throws
// meshinv::Error quoting `text` otherwise.
std::vector<int> parse_stage_iterations(const std::string& text);

}  // namespace meshinv::inversion
