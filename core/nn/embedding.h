#pragma once
// Lookup table y[b] = W[index[b]] (PyTorch's nn.Embedding): the generator's class embedding.
#include <cstdint>
#include <vector>

#include "core/nn/tensor.h"

namespace meshinv::nn {

class Embedding {
 public:
  // weight: count × dim (stored count × dim × 1 × 1), initially zero.
  Embedding(const std::string& name, int count, int dim);

  // indices: N entries in [0, count) → y: N × dim × 1 × 1. Throws meshinv::Error naming the
  // layer for an index out of range.
  void forward(const std::vector<int64_t>& indices, Tensor& y);
  // Adds the gradient of the looked-up rows to the weight gradient (indices get none).
  void backward(const Tensor& dy);

  int count() const { return count_; }
  int dim() const { return dim_; }
  std::vector<Parameter*> parameters() { return {&weight}; }

  Parameter weight;

 private:
  int count_, dim_;
  std::vector<int64_t> indices_;
};

}  // namespace meshinv::nn
