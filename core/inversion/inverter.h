#pragma once
// GAN inversion of one photo (method-reference §6): pre-process (§9), a camera (given, or estimated
// from the mask), z = the best of N random draws by the full objective (by default only among the
// best few by the texture-free terms, see InversionOptions::init_finalists), then stages of joint
// Adam updates of z and the camera (betas (0, 0.99), per-stage learning rates; the camera stays
// fixed where InversionOptions::camera_fine_tuning says so: by default a given camera). The result
// is the last iterate, as in the reference; then (ours) the shape is refined past the prior
// (shape_refinement.h) when InversionOptions::refinement asks for iterations, and folds at the
// mirror plane are put back (mirror_fold.h).
//
// `Inverter` keeps the model, the renderer and every buffer for a batch of photos (building it
// costs a model load).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/inversion/camera_estimation.h"
#include "core/inversion/inversion_options.h"
#include "core/inversion/objective.h"
#include "core/inversion/phase_profile.h"
#include "core/inversion/pose_variables.h"
#include "core/inversion/prepare_photo.h"
#include "core/inversion/progress.h"
#include "core/inversion/staged_optimisation.h"
#include "core/nn/adam.h"
#include "core/prior/generator.h"
#include "geometry/symmetry.h"

namespace meshinv::inversion {

class ShapeRefiner;

// Seconds per phase of one photo.
struct Timings {
  double prepare = 0, camera = 0, initialisation = 0, optimisation = 0, total = 0;
  double screening = 0;   // the part of initialisation spent screening candidates
  double refinement = 0;  // the shape refinement after the optimisation (0 without)
};

// What produced a result: GAN inversion (Inverter) or the no-prior baseline (DirectFitter,
// direct_fit.h).
enum class InversionMethod { gan_inversion, no_prior };
inline const char* inversion_method_name(InversionMethod method) {
  return method == InversionMethod::no_prior ? "no_prior" : "gan_inversion";
}

// What the shape refinement (shape_refinement.h) started from.
struct RefinementRecord {
  int iterations = 0;
  double mask_iou_before = 0;  // of the latent stages' final state
  LossTerms losses_before;     // the latent stages' final losses
  MatrixX3fR vertices_before;  // #V by 3: the latent stages' final shape
};

struct InversionResult {
  InversionMethod method = InversionMethod::gan_inversion;
  PreparedPhoto input;
  nn::Tensor z;                   // 1 × latent_dim; empty for the no-prior baseline
  std::int64_t class_index = -1;  // −1: unconditional
  WeakPerspectiveCamera<float> initial_camera, camera;
  std::optional<CameraEstimate> camera_estimate;  // set when the camera was estimated
  bool camera_fine_tuned = false;  // the pose optimiser ran (InversionOptions::camera_fine_tuning)
  LossTerms initial_losses;        // of the chosen z with the initial camera
  MatrixX3fR initial_vertices;     // #V by 3: the shape of the chosen z
  LossTerms final_losses;          // of the returned state
  int init_samples = 0;
  int init_finalists = 0;  // candidates the full objective scored (all of them without screening)
  std::vector<StageLog> stages;
  MatrixX3fR vertices;          // #V by 3, object space
  PlanarMap texture, mesh_map;  // generator outputs of z
  Image rendered_image;         // size × size × 3 in [−1, 1], background 0
  Image rendered_mask;          // size × size × 1 hard mask
  double mask_iou = 0;          // vs the pre-processed input mask (method-reference §8)
  std::optional<RefinementRecord> refinement;  // set when the shape was refined
  // Mirror pairs of vertices that had crossed the mirror plane, put back (mirror_fold.h), and
  // the shape before that (empty when none had).
  int unfolded_mirror_pairs = 0;
  MatrixX3fR unfolded_vertices_before;
  std::vector<std::string> warnings;
  // The generator's products (InversionOptions::precision resolved); fp32 for the baseline.
  nn::Precision precision = nn::Precision::fp32;
  Timings timings;      // wall clock
  Timings cpu_timings;  // process CPU, all threads
};

class Inverter {
 public:
  // Takes the model and sets its products' precision (nn::resolve_precision of options.precision);
  // builds the 16-ring template and the objective. Throws meshinv::Error for invalid options or
  // bf16 on a CPU without it.
  Inverter(std::unique_ptr<prior::Generator> generator, const InversionOptions& options);
  ~Inverter();
  // Inverts one pre-processed photo (prepare_photo). `class_index` follows the class rule
  // (core/prior/class_rule.h). `camera`: the reference's 7-vector camera of the pre-processed crop
  // (§3, §9); estimated from the mask when absent. Throws meshinv::Error for a class the rule
  // refuses or a non-finite camera.
  InversionResult invert(const PreparedPhoto& photo, std::optional<std::int64_t> class_index,
                         const std::optional<WeakPerspectiveCamera<float>>& camera,
                         const ProgressCallback& progress = {});
  const prior::Generator& generator() const { return *generator_; }
  const InversionOptions& options() const { return options_; }
  const Mesh& template_mesh() const { return template_; }
  // Time per phase of the last invert()'s optimisation iterations.
  const PhaseProfile& iteration_profile() { return objective_.profile(); }

 private:
  // The initial z: the best of options_.init_samples draws (zero for none).
  void choose_initial_latent(const std::vector<std::int64_t>& classes,
                             const WeakPerspectiveCamera<float>& camera,
                             const ProgressCallback& progress, nn::Tensor& z,
                             InversionResult& result);
  // The stages from z and result.initial_camera; sets the result's initial and final losses,
  // stages, z and final state (then refined when the options ask for it).
  void optimise(const std::vector<std::int64_t>& classes, const nn::Tensor& z,
                const ProgressCallback& progress, InversionResult& result);
  StagedProblem staged_problem(const std::vector<std::int64_t>& classes, bool fine_tune_camera);

  InversionOptions options_;
  std::unique_ptr<prior::Generator> generator_;
  Mesh template_;
  MirrorSymmetry symmetry_;  // of the template
  InversionObjective objective_;
  std::unique_ptr<ShapeRefiner> refiner_;  // null without refinement
  // Optimised variables, shaped as the reference's (z 1 × D; the pose).
  nn::Parameter z_;
  PoseVariables pose_;
  std::optional<nn::Adam> latent_adam_, pose_adam_;
};

// Σ(Mi·Mp) / Σ(Mi + Mp − Mi·Mp) over the first channels (method-reference §8). Throws
// meshinv::Error when the sizes differ.
double mask_iou(const Image& input_mask, const Image& predicted_mask);

}  // namespace meshinv::inversion
