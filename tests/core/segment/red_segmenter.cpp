#include "tests/core/segment/red_segmenter.h"

#include <nlohmann/json.hpp>

#include "core/nn/safetensors.h"
#include "core/segment/isnet.h"

namespace meshinv::test {

std::string write_red_segmenter(const ScratchFolder& folder) {
  const nlohmann::json graph = {{"values", 3},
                                {"input", 0},
                                {"input_shape", {1, 3, 64, 64}},
                                {"output", 2},
                                {"nodes",
                                 {{{"op", "conv"},
                                   {"name", "red"},
                                   {"inputs", {0}},
                                   {"output", 1},
                                   {"weight", "red.weight"},
                                   {"bias", "red.bias"},
                                   {"stride", 1},
                                   {"padding", 0},
                                   {"dilation", 1},
                                   {"relu", false}},
                                  {{"op", "sigmoid"}, {"name", "out"}, {"inputs", {1}}, {"output", 2}}}}};
  nn::Tensor weight(1, 3, 1, 1), bias(1, 1);
  weight.flat() << 20.0f, 0.0f, 0.0f;
  bias.flat() << -0.3f;
  const std::string path = folder.file("red.safetensors");
  nn::write_safetensors(path,
                        {{"architecture", segment::kIsNetArchitecture}, {"graph", graph.dump()}},
                        {{"red.weight", {1, 3, 1, 1}, &weight}, {"red.bias", {1}, &bias}});
  return path;
}

}  // namespace meshinv::test
