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
// Everything random comes from generators seeded by (seed, iteration, sample in the batch) and
// the batches are a function of the iteration (pseudogt_dataset.h), so a trainer restored from a
// checkpoint continues bit for bit as the uninterrupted one (same build and thread count).
//
// Data-parallel (issue 21, `mpirun -np R meshinv train`): rank r of R runs samples
// [⌊rB/R⌋, ⌊(r+1)B/R⌋) of each global batch of B, drawing each sample's mirroring coin and z from
// its index in the batch; the generator's batch norms use the whole batch's statistics (summed
// over the ranks in forward and backward), the losses divide by the whole batch's counts, and each
// network's gradients are summed over the ranks before its Adam step. So every rank keeps the same
// weights, and R ranks train what one process with batch B trains, up to float summation order.
// The state is the same on every rank: a checkpoint resumes on any rank count.
#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/nn/adam.h"
#include "core/scaleout/communicator.h"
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
  int64_t generated_images = 0;  // samples the generator produced (this rank's)
  int64_t batch_images = 0;      // samples of the batches (every rank's)
  double total() const;
};

class GanTrainer {
 public:
  // Fresh weights from `seed` (generator: PyTorch's default init with the zero mesh head,
  // §2.1; PatchGAN N(0, 0.02), §2.3). `dataset` and `communicator` (this rank among the ranks
  // that share each batch) must outlive the trainer. Throws meshinv::Error when the set's
  // texture resolution differs from the configuration's, or the batch has fewer samples than
  // there are ranks.
  GanTrainer(const TrainingConfig& config, const PseudoGtDataset& dataset,
             const Mesh& template_mesh, uint64_t seed,
             scaleout::Communicator& communicator = scaleout::single_process_communicator());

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
  scaleout::Communicator& communicator() { return communicator_; }
  // This rank's samples of each batch: [share_first(), share_first() + share_size()).
  int share_first() const { return share_first_; }
  int share_size() const { return share_size_; }

 private:
  struct RealBatch {
    nn::Tensor textured, mesh_map, photos;
    std::vector<WeakPerspectiveCamera<float>> cameras;
    std::vector<int64_t> classes;  // empty for an unconditional model
  };
  // This rank's share of the iteration's batch, mirrored by each sample's coin, and its z in z_.
  RealBatch load_batch();
  // The samples with a visible mask under each UV discriminator, over the whole batch.
  std::array<int, UvDiscriminators::kCount> masked_samples(
      const std::array<const nn::Tensor*, UvDiscriminators::kCount>& masks);
  void sum_losses_over_ranks(IterationLog& log);
  void discriminator_step(const RealBatch& real, const prior::GeneratorOutput& fake,
                          IterationLog& log);
  void generator_step(const RealBatch& real, const prior::GeneratorOutput& fake, IterationLog& log);
  std::vector<nn::StateEntry> checkpoint_entries(std::vector<nn::Tensor>& adam_tensors);
  std::map<std::string, std::string> checkpoint_metadata() const;

  TrainingConfig config_;
  const PseudoGtDataset& dataset_;
  uint64_t seed_;
  scaleout::Communicator& communicator_;
  int share_first_ = 0, share_size_ = 0;
  std::vector<float> gradient_buffer_;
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
