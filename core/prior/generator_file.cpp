#include "core/prior/generator_file.h"

#include "geometry/error.h"

namespace meshinv::prior {
namespace {

// Metadata claiming a network far larger than the file's tensors would otherwise be built (GBs)
// before the first tensor's shape could disagree with it.
void check_weights_fit_metadata(const nn::SafetensorsReader& reader,
                                const GeneratorConfig& config) {
  int64_t stored = 0;
  for (const std::string& name : reader.names()) {
    int64_t elements = 1;
    for (const int64_t d : reader.shape(name)) elements *= d;
    stored += elements;
  }
  const int64_t needed = config.minimum_weight_count();
  if (needed > stored) {
    throw file_error(reader.label(),
                     "model metadata (latent_dim, class_count, mesh_resolution, widths) describes "
                     "a network of at least " +
                         std::to_string(needed) + " weights, but the file holds " +
                         std::to_string(stored));
  }
}

// Batch-norm running variances are divided by (through their square root): a negative one makes
// every output NaN.
void check_running_variances(Generator& generator, const std::string& label) {
  for (const nn::StateEntry& entry : generator.state()) {
    const std::string suffix = ".running_var";
    if (entry.name.size() < suffix.size() ||
        entry.name.compare(entry.name.size() - suffix.size(), suffix.size(), suffix) != 0) {
      continue;
    }
    if ((entry.tensor->flat().array() < 0).any()) {
      throw file_error(label, "tensor " + entry.name + " has a negative variance");
    }
  }
}

}  // namespace

std::unique_ptr<Generator> load_generator(nn::SafetensorsReader& reader) {
  const GeneratorConfig config = generator_config_from_metadata(reader.metadata(), reader.label());
  check_weights_fit_metadata(reader, config);
  auto generator = std::make_unique<Generator>(config);
  nn::read_state(reader, generator->state());
  check_running_variances(*generator, reader.label());
  return generator;
}

std::unique_ptr<Generator> load_generator(const std::string& path) {
  nn::SafetensorsReader reader(path);
  return load_generator(reader);
}

void save_generator(const std::string& path, Generator& generator) {
  nn::write_state(path, generator.config().to_metadata(), generator.state());
}

}  // namespace meshinv::prior
