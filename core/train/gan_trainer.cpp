#include "core/train/gan_trainer.h"

#include <array>
#include <chrono>
#include <cstdio>
#include <random>
#include <sstream>

#include "core/nn/safetensors.h"
#include "core/prior/generator_file.h"
#include "core/train/gan_losses.h"
#include "core/train/generator_average.h"
#include "core/train/gradient_sum.h"
#include "core/train/seeding.h"
#include "core/train/virtual_mirroring.h"
#include "geometry/error.h"

namespace meshinv::train {
namespace {

constexpr char kCheckpointFormat[] = "meshinv_gan_checkpoint";
constexpr char kLogHeader[] =
    "iteration,step,uv_real,uv_fake,patch_real,patch_fake,generator_uv,generator_patch,flatness";
constexpr double kMirrorProbability = 0.5;  // method-reference §7
constexpr float kRealLabel = 1.0f, kFakeLabel = 0.0f;
constexpr double kPatchDiscriminatorScale = 0.5;  // pix2pix: ½(L_real + L_fake)
// Seed offsets of the independent initial draws.
constexpr uint64_t kGeneratorSeed = 1, kNormSeed = 2, kUvSeed = 3, kPatchSeed = 4;

using Clock = std::chrono::steady_clock;

class Stopwatch {
 public:
  explicit Stopwatch(double& total) : total_(total), start_(Clock::now()) {}
  ~Stopwatch() { total_ += std::chrono::duration<double>(Clock::now() - start_).count(); }

 private:
  double& total_;
  Clock::time_point start_;
};

std::unique_ptr<prior::Generator> fresh_generator(const prior::GeneratorConfig& config,
                                                  uint64_t seed) {
  auto generator = std::make_unique<prior::Generator>(config);
  generator->initialize_weights(uint32_t(derived_seed(seed, kGeneratorSeed)));
  return generator;
}

std::mt19937 seeded(uint64_t seed, uint64_t offset) {
  return std::mt19937(uint32_t(derived_seed(seed, offset)));
}

// A temporary engine for a constructor that draws from a reference (valid to the end of the
// full expression).
std::mt19937& lvalue(std::mt19937&& rng) { return rng; }

// Samples [first, first + count) of x into out.
void slice(const nn::Tensor& x, int first, int count, nn::Tensor& out) {
  out.resize(count, x.c(), x.h(), x.w());
  std::copy(x.sample(first), x.sample(first) + count * x.sample_size(), out.data());
}

// a, then b, along the batch.
void concatenate(const nn::Tensor& a, const nn::Tensor& b, nn::Tensor& out) {
  out.resize(a.n() + b.n(), a.c(), a.h(), a.w());
  std::copy(a.data(), a.data() + a.size(), out.data());
  std::copy(b.data(), b.data() + b.size(), out.data() + a.size());
}

void copy_into(const PlanarMap& map, nn::Tensor& tensor, int b, int first_channel) {
  std::copy(map.values.data(), map.values.data() + map.values.size(),
            tensor.plane(b, first_channel));
}

nn::AdamOptions adam_options(float learning_rate) {
  nn::AdamOptions options;
  options.learning_rate = learning_rate;
  options.beta1 = kAdamBeta1;
  options.beta2 = kAdamBeta2;
  return options;
}

// The engine of sample `sample` (its index in the whole batch) of iteration `iteration`: keyed by
// the sample rather than drawn in sequence, so a rank draws its share alone and any rank count
// draws the same batch.
std::mt19937_64 sample_engine(uint64_t seed, int64_t iteration, int sample) {
  return std::mt19937_64(derived_seed(derived_seed(seed, uint64_t(iteration)), uint64_t(sample)));
}

std::string format_double(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

}  // namespace

double TrainingTimings::total() const {
  return data + generator_forward + generator_backward + uv_forward + uv_backward + render +
         render_backward + patch_forward + patch_backward + optimiser;
}

GanTrainer::GanTrainer(const TrainingConfig& config, const PseudoGtDataset& dataset,
                       const Mesh& template_mesh, uint64_t seed,
                       scaleout::Communicator& communicator)
    : config_(config),
      dataset_(dataset),
      seed_(seed),
      communicator_(communicator),
      generator_(fresh_generator(config.generator, seed), uint32_t(derived_seed(seed, kNormSeed))),
      average_(fresh_generator(config.generator, seed), uint32_t(derived_seed(seed, kNormSeed))),
      uv_(config, config.generator.class_count, lvalue(seeded(seed, kUvSeed))),
      patch_("patch_d", 3, config.patch_channels, lvalue(seeded(seed, kPatchSeed))),
      renderer_(template_mesh, config.generator.mesh_resolution, config.image_size) {
  if (dataset.texture_resolution() != config.generator.texture_resolution) {
    throw file_error(dataset.folder(),
                     "pseudo-GT textures are " + std::to_string(dataset.texture_resolution()) +
                         "², the " + config.name + " configuration trains " +
                         std::to_string(config.generator.texture_resolution) + "²");
  }
  if (config.generator.class_count > 0 && dataset.class_count() > config.generator.class_count) {
    throw file_error(dataset.folder(), "the set has more classes than the configuration");
  }
  const int ranks = communicator.size(), rank = communicator.rank();
  if (config.batch_size < ranks) {
    throw Error("the batch of " + std::to_string(config.batch_size) +
                " samples cannot be shared by " + std::to_string(ranks) +
                " ranks (each needs at least one sample): use --batch " + std::to_string(ranks) +
                " or more, or fewer ranks");
  }
  share_first_ = int(int64_t(rank) * config.batch_size / ranks);
  share_size_ = int(int64_t(rank + 1) * config.batch_size / ranks) - share_first_;
  if (ranks > 1) {
    for (nn::BatchNorm* norm : generator_.generator().batch_norms())
      norm->communicator = &communicator;
  }
  copy_state(average_.state(), generator_.state());
  generator_adam_ = std::make_unique<nn::Adam>(generator_.parameters(),
                                               adam_options(config.generator_learning_rate));
  uv_adam_ = std::make_unique<nn::Adam>(uv_.parameters(),
                                        adam_options(config.discriminator_learning_rate));
  patch_adam_ = std::make_unique<nn::Adam>(patch_.parameters(),
                                           adam_options(config.discriminator_learning_rate));
}

GanTrainer::RealBatch GanTrainer::load_batch() {
  Stopwatch watch(timings_.data);
  const std::vector<int> indices =
      batch_indices(dataset_.size(), config_.batch_size, seed_, iteration_);
  const int n = share_size_, t = config_.generator.texture_resolution;
  const int m = config_.generator.mesh_resolution, s = config_.image_size;
  RealBatch batch;
  batch.textured.resize(n, kTextureAlphaChannels, t, t);
  batch.mesh_map.resize(n, 3, m, m);
  batch.photos.resize(n, 3, s, s);
  z_.resize(n, config_.generator.latent_dim);
  std::uniform_real_distribution<double> coin(0.0, 1.0);
  std::normal_distribution<float> normal;
  for (int b = 0; b < n; ++b) {
    std::mt19937_64 rng = sample_engine(seed_, iteration_, share_first_ + b);
    const bool mirrored = coin(rng) < kMirrorProbability;
    for (Eigen::Index i = 0; i < z_.sample_size(); ++i) z_.sample(b)[i] = normal(rng);
    PseudoGtSample sample = dataset_.load(indices[size_t(share_first_ + b)], s);
    if (mirrored) {
      sample.texture = mirror_uv_map(sample.texture);
      sample.alpha = mirror_uv_map(sample.alpha);
      sample.photo = flip_image_horizontally(sample.photo);
      sample.camera = mirror_camera(sample.camera);
    }
    copy_into(sample.texture, batch.textured, b, 0);
    copy_into(sample.alpha, batch.textured, b, 3);
    copy_into(sample.mesh_map, batch.mesh_map, b, 0);
    copy_into(sample.photo, batch.photos, b, 0);
    batch.cameras.push_back(sample.camera);
    if (config_.generator.class_count > 0) batch.classes.push_back(sample.class_index);
  }
  return batch;
}

IterationLog GanTrainer::step() {
  const RealBatch real = load_batch();
  const int n = real.textured.n();

  IterationLog log;
  log.iteration = iteration_;
  log.generator_step = iteration_ % (config_.discriminator_steps + 1) == 0;
  const prior::GeneratorOutput* fake = nullptr;
  {
    Stopwatch watch(timings_.generator_forward);
    fake = &generator_.forward(z_, real.classes, true);
  }
  timings_.generated_images += n;
  timings_.batch_images += config_.batch_size;
  // Generated textures seen through the real samples' visibility (method-reference §2.2).
  fake_textured_.resize(real.textured.shape());
  const Eigen::Index plane = real.textured.plane_size();
  for (int b = 0; b < n; ++b) {
    const float* alpha = real.textured.plane(b, 3);
    for (int c = 0; c < 3; ++c) {
      const float* texture = fake->texture.plane(b, c);
      float* out = fake_textured_.plane(b, c);
      for (Eigen::Index i = 0; i < plane; ++i) out[i] = texture[i] * alpha[i];
    }
    std::copy(alpha, alpha + plane, fake_textured_.plane(b, 3));
  }
  if (log.generator_step) {
    generator_step(real, *fake, log);
  } else {
    discriminator_step(real, *fake, log);
  }
  sum_losses_over_ranks(log);
  ++iteration_;
  log_.push_back(log);
  return log;
}

void GanTrainer::discriminator_step(const RealBatch& real, const prior::GeneratorOutput& fake,
                                    IterationLog& log) {
  const int n = real.textured.n();
  std::vector<int64_t> classes = real.classes;
  classes.insert(classes.end(), real.classes.begin(), real.classes.end());
  uv_adam_->zero_gradients();
  patch_adam_->zero_gradients();

  // UV discriminators on [real; fake].
  concatenate(real.textured, fake_textured_, combined_textured_);
  concatenate(real.mesh_map, fake.mesh_map, combined_mesh_);
  {
    Stopwatch watch(timings_.uv_forward);
    uv_.forward(combined_textured_, combined_mesh_, classes, true);
  }
  std::array<nn::Tensor, UvDiscriminators::kCount> gradients, real_masks, fake_masks;
  for (int k = 0; k < UvDiscriminators::kCount; ++k) {
    slice(uv_.mask(k), 0, n, real_masks[size_t(k)]);
    slice(uv_.mask(k), n, n, fake_masks[size_t(k)]);
  }
  // The fakes are seen through the real samples' α: one count serves both halves.
  const std::array<int, UvDiscriminators::kCount> masked =
      masked_samples({&real_masks[0], &real_masks[1]});
  for (int k = 0; k < UvDiscriminators::kCount; ++k) {
    nn::Tensor real_out, fake_out, real_grad, fake_grad;
    slice(uv_.output(k), 0, n, real_out);
    slice(uv_.output(k), n, n, fake_out);
    const float w = uv_.weight(k);
    const int m = masked[size_t(k)];
    log.uv_real +=
        w * masked_hinge_loss(real_out, real_masks[size_t(k)], HingeTarget::real, m, real_grad);
    log.uv_fake +=
        w * masked_hinge_loss(fake_out, fake_masks[size_t(k)], HingeTarget::fake, m, fake_grad);
    concatenate(real_grad, fake_grad, gradients[size_t(k)]);
    gradients[size_t(k)].flat() *= w;
  }
  {
    Stopwatch watch(timings_.uv_backward);
    uv_.backward(gradients, nullptr, nullptr, true);
  }

  // PatchGAN on [real photos; renders of the generated samples at the real cameras].
  {
    Stopwatch watch(timings_.render);
    concatenate(real.photos, renderer_.render(fake.texture, fake.mesh_map, real.cameras),
                combined_images_);
  }
  const nn::Tensor* scores = nullptr;
  {
    Stopwatch watch(timings_.patch_forward);
    scores = &patch_.forward(combined_images_);
  }
  nn::Tensor real_out, fake_out, real_grad, fake_grad, gradient;
  slice(*scores, 0, n, real_out);
  slice(*scores, n, n, fake_out);
  log.patch_real = least_squares_loss(real_out, kRealLabel, config_.batch_size, real_grad);
  log.patch_fake = least_squares_loss(fake_out, kFakeLabel, config_.batch_size, fake_grad);
  concatenate(real_grad, fake_grad, gradient);
  gradient.flat() *= float(kPatchDiscriminatorScale);
  {
    Stopwatch watch(timings_.patch_backward);
    patch_.backward(gradient, nullptr, true);
  }
  Stopwatch watch(timings_.optimiser);
  sum_gradients_over_ranks(uv_.parameters(), communicator_, gradient_buffer_);
  sum_gradients_over_ranks(patch_.parameters(), communicator_, gradient_buffer_);
  uv_adam_->step();
  patch_adam_->step();
}

void GanTrainer::generator_step(const RealBatch& real, const prior::GeneratorOutput& fake,
                                IterationLog& log) {
  const int n = real.textured.n();
  generator_adam_->zero_gradients();
  {
    Stopwatch watch(timings_.uv_forward);
    uv_.forward(fake_textured_, fake.mesh_map, real.classes, true);
  }
  std::array<nn::Tensor, UvDiscriminators::kCount> gradients;
  const std::array<int, UvDiscriminators::kCount> masked =
      masked_samples({&uv_.mask(0), &uv_.mask(1)});
  for (int k = 0; k < UvDiscriminators::kCount; ++k) {
    const float w = uv_.weight(k);
    log.generator_uv += w * masked_hinge_loss(uv_.output(k), uv_.mask(k), HingeTarget::generator,
                                              masked[size_t(k)], gradients[size_t(k)]);
    gradients[size_t(k)].flat() *= w;
  }
  {
    Stopwatch watch(timings_.uv_backward);
    uv_.backward(gradients, &textured_gradient_, &mesh_gradient_, false);
  }
  // d(texture·α)/dtexture = α; the α channel is the real sample's and gets no gradient.
  texture_gradient_.resize(fake.texture.shape());
  const Eigen::Index plane = fake.texture.plane_size();
  for (int b = 0; b < n; ++b) {
    const float* alpha = real.textured.plane(b, 3);
    for (int c = 0; c < 3; ++c) {
      const float* g = textured_gradient_.plane(b, c);
      float* out = texture_gradient_.plane(b, c);
      for (Eigen::Index i = 0; i < plane; ++i) out[i] = g[i] * alpha[i];
    }
  }

  const nn::Tensor* images = nullptr;
  {
    Stopwatch watch(timings_.render);
    images = &renderer_.render(fake.texture, fake.mesh_map, real.cameras);
  }
  const nn::Tensor* scores = nullptr;
  {
    Stopwatch watch(timings_.patch_forward);
    scores = &patch_.forward(*images);
  }
  nn::Tensor score_gradient;
  log.generator_patch = least_squares_loss(*scores, kRealLabel, config_.batch_size, score_gradient);
  score_gradient.flat() *= config_.patch_weight;
  {
    Stopwatch watch(timings_.patch_backward);
    patch_.backward(score_gradient, &image_gradient_, false);
  }
  {
    Stopwatch watch(timings_.render_backward);
    renderer_.backward(image_gradient_, render_texture_gradient_, render_mesh_gradient_);
    texture_gradient_.flat() += render_texture_gradient_.flat();
    mesh_gradient_.flat() += render_mesh_gradient_.flat();
    log.flatness = renderer_.flatness(fake.mesh_map, config_.flatness_weight, config_.batch_size,
                                      &mesh_gradient_);
  }
  {
    Stopwatch watch(timings_.generator_backward);
    generator_.backward(texture_gradient_, mesh_gradient_);
  }
  Stopwatch watch(timings_.optimiser);
  sum_gradients_over_ranks(generator_.parameters(), communicator_, gradient_buffer_);
  generator_adam_->step();
  const int64_t epoch = batch_epoch(dataset_.size(), config_.batch_size, iteration_);
  update_average(average_.state(), generator_.state(), average_decay(epoch));
}

std::array<int, UvDiscriminators::kCount> GanTrainer::masked_samples(
    const std::array<const nn::Tensor*, UvDiscriminators::kCount>& masks) {
  std::array<double, UvDiscriminators::kCount> counts{};
  for (size_t k = 0; k < counts.size(); ++k) counts[k] = samples_with_mask(*masks[k]);
  communicator_.all_reduce_sum(counts.data(), counts.size());
  std::array<int, UvDiscriminators::kCount> result{};
  for (size_t k = 0; k < counts.size(); ++k) result[k] = int(counts[k]);
  return result;
}

// Each rank's terms are its share's part of the whole batch's losses (gan_losses.h): their sums
// are the losses every rank logs.
void GanTrainer::sum_losses_over_ranks(IterationLog& log) {
  std::array<double*, 7> terms = {&log.uv_real,    &log.uv_fake,      &log.patch_real,
                                  &log.patch_fake, &log.generator_uv, &log.generator_patch,
                                  &log.flatness};
  std::array<double, 7> values{};
  for (size_t i = 0; i < terms.size(); ++i) values[i] = *terms[i];
  communicator_.all_reduce_sum(values.data(), values.size());
  for (size_t i = 0; i < terms.size(); ++i) *terms[i] = values[i];
}

std::vector<nn::StateEntry> GanTrainer::checkpoint_entries(std::vector<nn::Tensor>& adam_tensors) {
  std::vector<nn::StateEntry> entries;
  const auto add = [&](const std::string& prefix, const std::vector<nn::StateEntry>& state) {
    for (nn::StateEntry e : state) {
      e.name = prefix + e.name;
      entries.push_back(e);
    }
  };
  add("generator/", generator_.state());
  add("average/", average_.state());
  add("uv/", uv_.state());
  add("patch/", patch_.state());
  size_t count = 0;
  for (nn::Adam* adam : {generator_adam_.get(), uv_adam_.get(), patch_adam_.get()}) {
    count += 2 * adam->first_moments().size();
  }
  adam_tensors.resize(count);
  size_t next = 0;
  const std::array<std::pair<const char*, nn::Adam*>, 3> optimisers = {
      {{"generator", generator_adam_.get()}, {"uv", uv_adam_.get()}, {"patch", patch_adam_.get()}}};
  for (const auto& [name, adam] : optimisers) {
    for (int moment = 0; moment < 2; ++moment) {
      const auto& vectors = moment == 0 ? adam->first_moments() : adam->second_moments();
      for (size_t i = 0; i < vectors.size(); ++i) {
        nn::Tensor& t = adam_tensors[next++];
        t.resize(int(vectors[i].size()), 1);
        t.flat() = vectors[i];
        entries.push_back({std::string("adam_") + name + (moment == 0 ? "/first/" : "/second/") +
                               std::to_string(i),
                           &t,
                           {int64_t(vectors[i].size())}});
      }
    }
  }
  return entries;
}

std::map<std::string, std::string> GanTrainer::checkpoint_metadata() const {
  std::map<std::string, std::string> metadata = config_.generator.to_metadata();
  metadata["format"] = kCheckpointFormat;
  metadata["configuration"] = config_.name;
  metadata["seed"] = std::to_string(seed_);
  metadata["batch_size"] = std::to_string(config_.batch_size);
  metadata["pseudogt_items"] = std::to_string(dataset_.size());
  metadata["iteration"] = std::to_string(iteration_);
  metadata["adam_steps"] = std::to_string(generator_adam_->steps()) + "," +
                           std::to_string(uv_adam_->steps()) + "," +
                           std::to_string(patch_adam_->steps());
  metadata["log"] = training_log_csv(log_);
  return metadata;
}

void GanTrainer::save_checkpoint(const std::string& path) {
  std::vector<nn::Tensor> adam_tensors;
  const std::vector<nn::StateEntry> entries = checkpoint_entries(adam_tensors);
  nn::write_state(path, checkpoint_metadata(), entries);
}

void GanTrainer::load_checkpoint(const std::string& path) {
  nn::SafetensorsReader reader(path);
  const std::map<std::string, std::string> expected = checkpoint_metadata();
  for (const char* key : {"format", "configuration", "seed", "batch_size", "pseudogt_items",
                          "latent_dim", "class_count", "texture_resolution", "widths"}) {
    const std::string& value = reader.metadata_value(key);
    if (value != expected.at(key)) {
      throw file_error(path, std::string("checkpoint has ") + key + " = " + value +
                                 ", this training has " + expected.at(key));
    }
  }
  std::vector<nn::Tensor> adam_tensors;
  const std::vector<nn::StateEntry> entries = checkpoint_entries(adam_tensors);
  nn::read_state(reader, entries);
  const int64_t iteration = std::stoll(reader.metadata_value("iteration"));
  std::vector<int> steps;
  std::istringstream in(reader.metadata_value("adam_steps"));
  for (std::string item; std::getline(in, item, ',');) steps.push_back(std::stoi(item));
  if (steps.size() != 3) throw file_error(path, "checkpoint metadata adam_steps is malformed");
  size_t next = 0;
  const std::array<nn::Adam*, 3> optimisers = {generator_adam_.get(), uv_adam_.get(),
                                               patch_adam_.get()};
  for (size_t k = 0; k < optimisers.size(); ++k) {
    const size_t count = optimisers[k]->first_moments().size();
    std::vector<Eigen::VectorXf> first, second;
    for (size_t i = 0; i < count; ++i) first.push_back(adam_tensors[next++].flat());
    for (size_t i = 0; i < count; ++i) second.push_back(adam_tensors[next++].flat());
    optimisers[k]->restore(steps[k], std::move(first), std::move(second));
  }
  std::vector<IterationLog> log = parse_training_log_csv(reader.metadata_value("log"), path);
  if (int64_t(log.size()) != iteration) {
    throw file_error(path, "checkpoint log has " + std::to_string(log.size()) +
                               " iterations, its iteration count is " + std::to_string(iteration));
  }
  iteration_ = iteration;
  log_ = std::move(log);
}

void GanTrainer::save_model(const std::string& path) {
  average_.fold();
  prior::save_generator(path, average_.generator());
}

std::string training_log_csv(const std::vector<IterationLog>& log) {
  std::string text = std::string(kLogHeader) + "\n";
  for (const IterationLog& l : log) {
    text += std::to_string(l.iteration) + (l.generator_step ? ",G" : ",D");
    for (double v : {l.uv_real, l.uv_fake, l.patch_real, l.patch_fake, l.generator_uv,
                     l.generator_patch, l.flatness}) {
      text += "," + format_double(v);
    }
    text += "\n";
  }
  return text;
}

std::vector<IterationLog> parse_training_log_csv(const std::string& text,
                                                 const std::string& where) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line != kLogHeader) {
    throw file_error(where, "training log does not start with its header");
  }
  std::vector<IterationLog> log;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<std::string> f;
    std::istringstream fields(line);
    for (std::string item; std::getline(fields, item, ',');) f.push_back(item);
    if (f.size() != 9 || (f[1] != "G" && f[1] != "D")) {
      throw file_error(where, "malformed training log line \"" + line + "\"");
    }
    IterationLog l;
    try {
      l.iteration = std::stoll(f[0]);
      l.generator_step = f[1] == "G";
      double* values[] = {&l.uv_real,      &l.uv_fake,         &l.patch_real, &l.patch_fake,
                          &l.generator_uv, &l.generator_patch, &l.flatness};
      for (size_t i = 0; i < 7; ++i) *values[i] = std::stod(f[i + 2]);
    } catch (const std::exception&) {
      throw file_error(where, "malformed training log line \"" + line + "\"");
    }
    log.push_back(l);
  }
  return log;
}

}  // namespace meshinv::train
