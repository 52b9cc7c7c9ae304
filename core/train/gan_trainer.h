#pragma once
// GAN pre-training of the ConvMesh generator on a pseudo-GT set (method-reference §2, §7;
// MeshInversion's run_pretraining.py): per iteration one batch of real samples (virtually
// mirrored with p = 1/2) and one batch of z ~ N(0, I);
// - iterations with it % 3 ≠ 0 are discriminator steps: the UV discriminators (hinge, α-masked)
//   on real vs generated maps, the PatchGAN (LSGAN, ½(real + fake)) on real photos vs renders of
//   generated samples at the real samples' cameras;
// - it % 3 = 0 is a generator step: L_G = L_uv + 0.2·L_2D + 1e-4·L_flat, Adam, then the EMA.
// Adam (0, 0.9), lr 1e-4 (G) and 4e-4 (both discriminators). MeshInversion's PatchGAN gradient
// accumulation (it zeroes the wrong optimiser, §7) is not reproduced: every step starts from
// zero gradients.
//
// Everything random comes from generators seeded by (seed, iteration) and the batches are a
// function of the iteration (pseudogt_dataset.h), so a trainer restored from a checkpoint
// continues bit for bit as the uninterrupted one (same build and thread count).
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/nn/adam.h"
#include "core/train/batch_renderer.h"
#include "core/train/patch_discriminator.h"
#include "core/train/pseudogt_dataset.h"
#include "core/train/trainable_generator.h"
#include "core/train/training_config.h"
#include "core/train/uv_discriminators.h"

namespace meshinv::train {

struct IterationLog {
  int64_t iteration = 0;
  bool generator_step = false;
  // Discriminator steps (weighted over the UV discriminators); 0 in generator steps.
  double uv_real = 0, uv_fake = 0, patch_real = 0, patch_fake = 0;
  // Generator steps (unweighted terms); 0 in discriminator steps.
  double generator_uv = 0, generator_patch = 0, flatness = 0;
};

// Seconds spent per component since construction (or load), for throughput figures.
struct TrainingTimings {
  double data = 0, generator_forward = 0, generator_backward = 0, uv_forward = 0, uv_backward = 0,
         render = 0, render_backward = 0, patch_forward = 0, patch_backward = 0, optimiser = 0;
  int64_t generated_images = 0;  // samples the generator produced
  double total() const;
};

class GanTrainer {
 public:
  // Fresh weights from `seed` (generator: PyTorch's default init with the zero mesh head,
  // §2.1; PatchGAN N(0, 0.02), §2.3). `dataset` must outlive the trainer. Throws
  // meshinv::Error when the set's texture resolution differs from the configuration's.
  GanTrainer(const TrainingConfig& config, const PseudoGtDataset& dataset,
             const Mesh& template_mesh, uint64_t seed);

  // Runs iteration iteration() and returns its losses.
  IterationLog step();
  int64_t iteration() const { return iteration_; }
  const std::vector<IterationLog>& log() const { return log_; }
  const TrainingTimings& timings() const { return timings_; }

  // Writes every piece of state (generator, average, discriminators, the three Adam states,
  // iteration, seed and the loss log) atomically.
  void save_checkpoint(const std::string& path);
  // Restores what save_checkpoint wrote. Throws meshinv::Error naming the file when it was
  // written for another configuration, seed, batch size or pseudo-GT set size.
  void load_checkpoint(const std::string& path);
  // The averaged generator with its spectral norms folded, in the generator file format that
  // `meshinv generate` and `meshinv reconstruct` load.
  void save_model(const std::string& path);

  TrainableGenerator& generator() { return generator_; }
  TrainableGenerator& average() { return average_; }
  UvDiscriminators& uv_discriminators() { return uv_; }
  PatchDiscriminator& patch_discriminator() { return patch_; }
  const TrainingConfig& config() const { return config_; }

 private:
  struct RealBatch {
    nn::Tensor textured, mesh_map, photos;
    std::vector<WeakPerspectiveCamera<float>> cameras;
    std::vector<int64_t> classes;  // empty for an unconditional model
  };
  RealBatch load_batch(std::mt19937_64& rng);
  void discriminator_step(const RealBatch& real, const prior::GeneratorOutput& fake,
                          IterationLog& log);
  void generator_step(const RealBatch& real, const prior::GeneratorOutput& fake, IterationLog& log);
  std::vector<nn::StateEntry> checkpoint_entries(std::vector<nn::Tensor>& adam_tensors);
  std::map<std::string, std::string> checkpoint_metadata() const;

  TrainingConfig config_;
  const PseudoGtDataset& dataset_;
  uint64_t seed_;
  TrainableGenerator generator_, average_;
  UvDiscriminators uv_;
  PatchDiscriminator patch_;
  std::unique_ptr<nn::Adam> generator_adam_, uv_adam_, patch_adam_;
  BatchRenderer renderer_;
  int64_t iteration_ = 0;
  std::vector<IterationLog> log_;
  TrainingTimings timings_;
  nn::Tensor fake_textured_, combined_textured_, combined_mesh_, combined_images_, z_;
  nn::Tensor textured_gradient_, mesh_gradient_, texture_gradient_, image_gradient_,
      render_texture_gradient_, render_mesh_gradient_;
};

// The log as CSV (header + one line per iteration, full precision) and back; parse throws
// meshinv::Error naming `where` on a malformed line.
std::string training_log_csv(const std::vector<IterationLog>& log);
std::vector<IterationLog> parse_training_log_csv(const std::string& text, const std::string& where);

}  // namespace meshinv::train
