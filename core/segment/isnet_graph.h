#pragma once
// The layer graph of a segmenter file, as tools/convert_isnet.py writes it into the metadata key
// "graph" (JSON): values 0 … V−1 (feature maps), the input value and its N × C × H × W shape, the
// output value, and the nodes in an order where every value is written once before it is read.
// Parsing checks all of that, so that running the graph cannot index out of range; shapes are
// checked where the weights are known (core/segment/isnet.h).
#include <string>
#include <vector>

#include "core/nn/tensor.h"

namespace meshinv::segment {

enum class IsNetOp { conv, relu, max_pool, resize, concat, add, sigmoid };

struct IsNetNode {
  IsNetOp op = IsNetOp::conv;
  std::string name;         // the ONNX node's, for messages
  std::vector<int> inputs;  // value ids
  int output = 0;
  // conv: the file's tensors, square stride / zero padding / dilation, ReLU fused after it.
  std::string weight, bias;
  int stride = 1, padding = 0, dilation = 1;
  bool relu = false;
  // max_pool: square window `kernel` moved by `stride`; ceil keeps the partial last windows.
  int kernel = 0;
  bool ceil = false;
  // resize: the output height and width.
  int size_h = 0, size_w = 0;
};

struct IsNetGraph {
  int value_count = 0;
  int input = 0, output = 0;
  nn::Shape input_shape;
  std::vector<IsNetNode> nodes;
};

// Parses the "graph" metadata of the file `label`. Throws meshinv::Error naming the file and the
// node for invalid JSON, an unknown op, a missing or out-of-range field, a value read before it is
// written or written twice, or an output that no node writes.
IsNetGraph parse_isnet_graph(const std::string& text, const std::string& label);

}  // namespace meshinv::segment
