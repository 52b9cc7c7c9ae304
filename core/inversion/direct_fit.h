#pragma once
// The no-prior baseline of the paper's central comparison: the same photo pre-processing (§9),
// camera (given, or estimated from the mask exactly as the inversion does, on the undeformed
// template: the baseline has no mean shape), losses (DirectObjective) and stages as the GAN
// inversion (§6), but Adam updates the half mesh map and the half texture themselves instead of
// z. It starts from the template sphere (zero displacement) and a uniform texture.
//
// `DirectFitter` keeps the template, the renderer and every buffer for a batch of photos;
// its results are InversionResults with method no_prior (no z), written by the same
// core/reconstruction code as the inversion's.
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/inversion/direct_objective.h"
#include "core/inversion/inversion_options.h"
#include "core/inversion/inverter.h"

namespace meshinv::inversion {

// The uniform colour the texture starts from (the baseline's texels that no pixel sees keep it).
enum class TextureStart {
  photo_mean,  // the mean colour of the photo's pixels under the pre-processed mask
  grey,        // mid-grey, 0 in [−1, 1]
};
// "photo-mean" or "grey"; throws meshinv::Error listing the choices for another.
TextureStart parse_texture_start(const std::string& text);
const char* texture_start_name(TextureStart start);

// Defaults: docs/reconstruction.md, "No-prior baseline", says why.
inline constexpr int kDirectTextureResolution = 128;  // the bundled small prior's texture
inline constexpr int kDirectTemplateRings = 31;       // the cars template (method-reference §1.2)
// The smoothness term is on for the baseline: without a prior nothing else keeps the deformed
// sphere a surface (without it the mask term folds it: ~650–1200 self-intersecting face pairs on
// the val cars; 1e-3 gives none at a mask IoU 0.01–0.04 lower, 1e-2 costs 0.06–0.1 more).
inline constexpr double kDirectSmoothnessWeight = 1e-3;
// Adam's betas for the two maps (the camera keeps the inversion's (0, 0.99)): with β1 = 0 every
// step moves each of the ~50k coefficients by about ±lr whatever the noise of the subsampled
// Chamfer gradients, which crumpled the mesh (hundreds of self-intersecting face pairs on the
// val cars); momentum averages that noise out.
inline constexpr float kDirectMapAdamBeta1 = 0.9f, kDirectMapAdamBeta2 = 0.999f;
// Per-stage Adam learning rates: the inversion's z schedule (1, 1/2, 1/10, 1/20 of the first,
// method-reference §6) scaled to displacement coefficients and texture logits.
inline constexpr std::array<float, 4> kDirectShapeLearningRates = {1e-2f, 5e-3f, 1e-3f, 5e-4f};
inline constexpr std::array<float, 4> kDirectTextureLearningRates = {1e-1f, 5e-2f, 1e-2f, 5e-3f};

struct DirectFitOptions {
  int texture_resolution = kDirectTextureResolution;  // full texture side T (half: T × T/2)
  int template_rings = kDirectTemplateRings;
  TextureStart texture_start = TextureStart::photo_mean;
  std::vector<float> shape_learning_rates = {kDirectShapeLearningRates.begin(),
                                             kDirectShapeLearningRates.end()};
  std::vector<float> texture_learning_rates = {kDirectTextureLearningRates.begin(),
                                               kDirectTextureLearningRates.end()};
};

// InversionOptions for the baseline: the inversion's defaults (image size, stages, pose
// learning rates, camera search, seed) with the smoothness term on at kDirectSmoothnessWeight
// and the early stop off (every stage runs in full).
InversionOptions direct_fit_inversion_options();

// Throws meshinv::Error naming the option: texture size not a positive multiple of 4, rings
// other than 16 or 31, fewer learning rates than `stages` or one that is not positive and
// finite.
void validate(const DirectFitOptions& options, size_t stages);

class DirectFitter {
 public:
  // Builds the template and the objective. `options`: the stages, pose learning rates, whether
  // the camera is fine-tuned, losses (the latent term does not apply), camera search, seed,
  // threads. Throws meshinv::Error for invalid options.
  DirectFitter(const InversionOptions& options, const DirectFitOptions& direct);
  // Fits one pre-processed photo (prepare_photo). `camera`: the 7-vector camera of the
  // pre-processed crop (§3, §9); estimated from the mask when absent. Throws meshinv::Error for a
  // non-finite camera.
  InversionResult fit(const PreparedPhoto& photo,
                      const std::optional<WeakPerspectiveCamera<float>>& camera,
                      const ProgressCallback& progress = {});
  const InversionOptions& options() const { return options_; }
  const DirectFitOptions& direct_options() const { return direct_; }
  const Mesh& template_mesh() const { return template_; }

 private:
  // The stages from the template, a uniform texture and result.initial_camera; sets the
  // result's initial and final losses, stages and final state.
  void optimise(const ProgressCallback& progress, InversionResult& result);

  InversionOptions options_;
  DirectFitOptions direct_;
  Mesh template_;
  DirectObjective objective_;
};

}  // namespace meshinv::inversion
