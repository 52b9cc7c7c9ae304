#pragma once
// Generator model files: safetensors with the configuration in the metadata
// (GeneratorConfig::to_metadata) and the reference's state-dict names with spectral norms folded
// (`blkN.convK.weight`, no `weight_orig`/`weight_u`/`weight_v`); tools/convert_checkpoint.py
// writes them from an official checkpoint.
#include <memory>
#include <string>

#include "core/nn/safetensors.h"
#include "core/prior/generator.h"

namespace meshinv::prior {

// Builds the generator its metadata describes and loads every tensor. Throws meshinv::Error
// naming the file (and the tensor) for a bad file, a configuration that does not match the
// tensors, a missing or unexpected tensor, or a non-finite weight.
std::unique_ptr<Generator> load_generator(const std::string& path);
std::unique_ptr<Generator> load_generator(nn::SafetensorsReader& reader);

// Writes the generator's configuration and state atomically.
void save_generator(const std::string& path, Generator& generator);

}  // namespace meshinv::prior
