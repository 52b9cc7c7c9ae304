#include "core/prior/generator_file.h"

namespace meshinv::prior {

std::unique_ptr<Generator> load_generator(nn::SafetensorsReader& reader) {
  const GeneratorConfig config = generator_config_from_metadata(reader.metadata(), reader.label());
  auto generator = std::make_unique<Generator>(config);
  nn::read_state(reader, generator->state());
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
