// libFuzzer target for the model-file loader: the bytes of a would-be safetensors file go through
// the header parser, every tensor is read as float32 with its own shape, and a generator is built
// and loaded from it. Any meshinv::Error is a correct rejection; a crash, a sanitizer report or
// another exception is a bug. Seed corpus: a real small model (fuzz/README.md).
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/nn/safetensors.h"
#include "core/prior/generator_file.h"
#include "geometry/error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    meshinv::nn::SafetensorsReader reader =
        meshinv::nn::SafetensorsReader::from_bytes(bytes, "fuzz input");
    for (const std::string& name : reader.names()) {
      const std::vector<int64_t>& shape = reader.shape(name);
      int64_t count = 1;
      for (const int64_t d : shape) count *= d;
      meshinv::nn::Tensor tensor;
      try {
        reader.read(name, shape, tensor, {int(count), 1, 1, 1});
      } catch (const meshinv::Error&) {
      }
    }
    meshinv::nn::SafetensorsReader fresh =
        meshinv::nn::SafetensorsReader::from_bytes(bytes, "fuzz input");
    meshinv::prior::load_generator(fresh);
  } catch (const meshinv::Error&) {
  }
  return 0;
}
