#pragma once
// IS-Net (DIS, Qin et al. 2022), the salient-object segmenter, run on core/nn in float32 from a
// file that tools/convert_isnet.py writes (scripts/fetch-segmenter.sh: the fp16 "medium" export of
// @imgly/background-removal-data, docs/segmentation.md). The file's graph (core/segment/
// isnet_graph.h) is run as it stands: 3 × 3 convolutions (dilated ones included) with their ReLU,
// 2 × 2 max pooling with ceil rounding, bilinear half-pixel resizing, channel concatenation, sums
// and the final sigmoid.
//
// Building one is expensive (the weights are read, widened from fp16 and, for the Winograd layers,
// transformed at the first forward): keep the object for a batch of photos. It keeps every
// activation buffer between calls too: the graph's values share a few buffers, each value given a
// free one as the one before it is last read (first fit by size), so a second photo touches no
// new memory (fresh pages cost ~15 µs each on this machine).
#include <memory>
#include <string>
#include <vector>

#include "core/nn/conv2d.h"
#include "core/nn/safetensors.h"
#include "core/nn/tensor.h"
#include "core/segment/isnet_graph.h"

namespace meshinv::segment {

inline constexpr char kIsNetArchitecture[] = "isnet";

class IsNet {
 public:
  // Reads and checks `path`: its architecture, graph, every weight's dtype (F16 or F32), shape
  // and finiteness, the shapes along the graph, and that no tensor is left over. Throws
  // meshinv::Error naming the file (and the node or tensor): a missing file names
  // scripts/fetch-segmenter.sh, which makes one.
  explicit IsNet(const std::string& path);

  // The network's input, N × 3 × H × W (1 × 3 × 1024 × 1024 for the real model).
  const nn::Shape& input_shape() const { return graph_.input_shape; }
  // The output's shape (1 × 1 × H × W: per-pixel object probabilities).
  const nn::Shape& output_shape() const { return shapes_[size_t(graph_.output)]; }

  // x: input_shape(), already normalised ((v − 128) / 256 for 8-bit RGB v). Returns the output,
  // valid until the next call.
  const nn::Tensor& forward(const nn::Tensor& x);

  // Floats held by the activation buffers (after the first forward, for this graph).
  Eigen::Index buffer_floats() const;
  // Multiply-adds × 2 of one forward.
  double forward_flops() const;
  const std::string& path() const { return path_; }

 private:
  void load_layers(nn::SafetensorsReader& reader);
  void plan_buffers();
  const nn::Tensor& value(int id, const nn::Tensor& input) const;

  std::string path_;
  IsNetGraph graph_;
  std::vector<nn::Shape> shapes_;                   // per value
  std::vector<std::unique_ptr<nn::Conv2d>> convs_;  // per node (null unless conv)
  std::vector<int> buffer_of_;  // per value: index into buffers_ (−1: the input)
  std::vector<nn::Tensor> buffers_;
};

}  // namespace meshinv::segment
