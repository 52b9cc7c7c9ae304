#pragma once
// A network's stored state as a list of named tensors (PyTorch's state dict): weights, biases
// and buffers such as batch-norm running statistics, each with the shape the model file records.
#include <map>
#include <string>
#include <vector>

#include "core/nn/safetensors.h"
#include "core/nn/tensor.h"

namespace meshinv::nn {

struct StateEntry {
  std::string name;
  Tensor* tensor;
  std::vector<int64_t> file_shape;  // PyTorch's shape, e.g. (out, in) for a Linear weight
};

// Reads every entry from `reader` (dtype, shape and finiteness checked, see
// SafetensorsReader::read), then fails on any tensor of the file that no entry named.
void read_state(SafetensorsReader& reader, const std::vector<StateEntry>& entries);
// Writes the entries in order with `metadata`, atomically.
void write_state(const std::string& path, const std::map<std::string, std::string>& metadata,
                 const std::vector<StateEntry>& entries);

}  // namespace meshinv::nn
