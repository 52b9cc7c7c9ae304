#include "core/segment/isnet.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <limits>

#include "core/nn/activations.h"
#include "core/nn/pooling.h"
#include "core/nn/resize_bilinear.h"
#include "geometry/error.h"

namespace meshinv::segment {
namespace {

[[noreturn]] void node_error(const std::string& path, const IsNetNode& node,
                             const std::string& problem) {
  throw file_error(path, "segmenter graph: " + node.name + ": " + problem);
}

nn::PoolRounding rounding(const IsNetNode& node) {
  return node.ceil ? nn::PoolRounding::ceil : nn::PoolRounding::floor;
}

}  // namespace

IsNet::IsNet(const std::string& path) : path_(path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    throw file_error(path,
                     "no segmentation model here: run scripts/fetch-segmenter.sh, which downloads "
                     "IS-Net (npm @imgly/background-removal-data) and writes this file");
  }
  nn::SafetensorsReader reader(path);
  const auto architecture = reader.metadata().find("architecture");
  if (architecture == reader.metadata().end() || architecture->second != kIsNetArchitecture) {
    throw file_error(path, "not a segmenter model (architecture \"" +
                               (architecture == reader.metadata().end() ? std::string("none")
                                                                        : architecture->second) +
                               "\", expected \"" + kIsNetArchitecture +
                               "\"): write one with scripts/fetch-segmenter.sh");
  }
  graph_ = parse_isnet_graph(reader.metadata_value("graph"), path);
  load_layers(reader);
  reader.check_all_read();
  const nn::Shape& output = output_shape();
  if (output.c != 1 || output.n != graph_.input_shape.n) {
    throw file_error(path, "segmenter graph: the output " + output.to_string() +
                               " is not one probability map per input");
  }
  plan_buffers();
}

void IsNet::load_layers(nn::SafetensorsReader& reader) {
  shapes_.assign(size_t(graph_.value_count), nn::Shape{});
  shapes_[size_t(graph_.input)] = graph_.input_shape;
  convs_.resize(graph_.nodes.size());
  for (size_t i = 0; i < graph_.nodes.size(); ++i) {
    const IsNetNode& node = graph_.nodes[i];
    const nn::Shape& in = shapes_[size_t(node.inputs[0])];
    nn::Shape out = in;
    switch (node.op) {
      case IsNetOp::conv: {
        const std::vector<int64_t>& w = reader.shape(node.weight);
        if (w.size() != 4 || w[1] != in.c || w[2] != w[3] || w[0] < 1 || w[2] < 1) {
          node_error(path_, node,
                     "weight \"" + node.weight + "\" has shape " + nn::shape_string(w) +
                         ", not a square kernel over the input's " + std::to_string(in.c) +
                         " channels");
        }
        const int outputs = int(w[0]), kernel = int(w[2]);
        nn::Conv2dOptions options;
        options.kernel_h = options.kernel_w = kernel;
        options.stride_h = options.stride_w = node.stride;
        options.pad_h = options.pad_w = node.padding;
        options.dilation_h = options.dilation_w = node.dilation;
        if (in.h + 2 * node.padding < node.dilation * (kernel - 1) + 1 ||
            in.w + 2 * node.padding < node.dilation * (kernel - 1) + 1) {
          node_error(path_, node, "input " + in.to_string() + " is smaller than the kernel");
        }
        auto conv = std::make_unique<nn::Conv2d>(node.name, in.c, outputs, options);
        reader.read_widened(node.weight, w, conv->weight.value, {outputs, in.c, kernel, kernel});
        reader.read_widened(node.bias, {w[0]}, conv->bias.value, {outputs, 1, 1, 1});
        out = conv->output_shape(in);
        convs_[i] = std::move(conv);
        break;
      }
      case IsNetOp::max_pool:
        if (in.h < node.kernel || in.w < node.kernel)
          node_error(path_, node, "input " + in.to_string() + " is smaller than the window");
        out.h = nn::pooled_windows(in.h, node.kernel, node.stride, rounding(node));
        out.w = nn::pooled_windows(in.w, node.kernel, node.stride, rounding(node));
        break;
      case IsNetOp::resize:
        out.h = node.size_h;
        out.w = node.size_w;
        break;
      case IsNetOp::concat:
        out.c = 0;
        for (const int id : node.inputs) {
          const nn::Shape& s = shapes_[size_t(id)];
          if (s.n != in.n || s.h != in.h || s.w != in.w) {
            node_error(
                path_, node,
                "concatenates " + in.to_string() + " with " + s.to_string() + ": sizes differ");
          }
          out.c += s.c;
        }
        break;
      case IsNetOp::add:
        if (shapes_[size_t(node.inputs[1])] != in) {
          node_error(
              path_, node,
              "adds " + in.to_string() + " and " + shapes_[size_t(node.inputs[1])].to_string());
        }
        break;
      case IsNetOp::relu:
      case IsNetOp::sigmoid:
        break;
    }
    shapes_[size_t(node.output)] = out;
  }
}

void IsNet::plan_buffers() {
  // Per value, the last node that reads it (0 for none: every reader comes after the writer).
  std::vector<size_t> last_read(size_t(graph_.value_count), 0);
  for (size_t i = 0; i < graph_.nodes.size(); ++i) {
    for (const int id : graph_.nodes[i].inputs) last_read[size_t(id)] = i;
  }
  last_read[size_t(graph_.output)] = std::numeric_limits<size_t>::max();
  buffer_of_.assign(size_t(graph_.value_count), -1);
  std::vector<Eigen::Index> capacity;
  std::vector<int> free;
  const auto release = [&](int id) {
    const int buffer = buffer_of_[size_t(id)];
    if (buffer >= 0 && std::find(free.begin(), free.end(), buffer) == free.end())
      free.push_back(buffer);
  };
  for (size_t i = 0; i < graph_.nodes.size(); ++i) {
    const IsNetNode& node = graph_.nodes[i];
    const Eigen::Index need = shapes_[size_t(node.output)].count();
    // The smallest free buffer that holds the value, else the largest (it grows), else a new one.
    auto chosen = free.end();
    for (auto it = free.begin(); it != free.end(); ++it) {
      if (chosen == free.end()) {
        chosen = it;
        continue;
      }
      const Eigen::Index have = capacity[size_t(*it)], best = capacity[size_t(*chosen)];
      const bool fits = have >= need, best_fits = best >= need;
      if ((fits && (!best_fits || have < best)) || (!fits && !best_fits && have > best))
        chosen = it;
    }
    int buffer = int(capacity.size());
    if (chosen == free.end()) {
      capacity.push_back(need);
    } else {
      buffer = *chosen;
      free.erase(chosen);
      capacity[size_t(buffer)] = std::max(capacity[size_t(buffer)], need);
    }
    buffer_of_[size_t(node.output)] = buffer;
    for (const int id : node.inputs) {
      if (last_read[size_t(id)] == i) release(id);
    }
    if (last_read[size_t(node.output)] <= i) release(node.output);
  }
  buffers_.resize(capacity.size());
}

const nn::Tensor& IsNet::value(int id, const nn::Tensor& input) const {
  return id == graph_.input ? input : buffers_[size_t(buffer_of_[size_t(id)])];
}

const nn::Tensor& IsNet::forward(const nn::Tensor& x) {
  nn::check_shape(x, graph_.input_shape, path_ + ": segmenter input");
  for (size_t i = 0; i < graph_.nodes.size(); ++i) {
    const IsNetNode& node = graph_.nodes[i];
    nn::Tensor& y = buffers_[size_t(buffer_of_[size_t(node.output)])];
    const nn::Tensor& a = value(node.inputs[0], x);
    switch (node.op) {
      case IsNetOp::conv:
        convs_[i]->forward(a, y);
        if (node.relu) nn::relu(y, y);
        break;
      case IsNetOp::relu:
        nn::relu(a, y);
        break;
      case IsNetOp::sigmoid:
        nn::sigmoid(a, y);
        break;
      case IsNetOp::max_pool:
        nn::max_pool(a, node.kernel, node.stride, y, rounding(node));
        break;
      case IsNetOp::resize:
        nn::resize_bilinear(a, node.size_h, node.size_w, y);
        break;
      case IsNetOp::add: {
        const nn::Tensor& b = value(node.inputs[1], x);
        y.resize(a.shape());
        y.flat() = a.flat() + b.flat();
        break;
      }
      case IsNetOp::concat: {
        y.resize(shapes_[size_t(node.output)]);
        for (int b = 0; b < y.n(); ++b) {
          float* out = y.sample(b);
          for (const int id : node.inputs) {
            const nn::Tensor& part = value(id, x);
            std::memcpy(out, part.sample(b), sizeof(float) * size_t(part.sample_size()));
            out += part.sample_size();
          }
        }
        break;
      }
    }
  }
  return value(graph_.output, x);
}

Eigen::Index IsNet::buffer_floats() const {
  Eigen::Index total = 0;
  std::vector<Eigen::Index> capacity(buffers_.size(), 0);
  for (int v = 0; v < graph_.value_count; ++v) {
    if (buffer_of_[size_t(v)] >= 0) {
      Eigen::Index& c = capacity[size_t(buffer_of_[size_t(v)])];
      c = std::max(c, shapes_[size_t(v)].count());
    }
  }
  for (const Eigen::Index c : capacity) total += c;
  return total;
}

double IsNet::forward_flops() const {
  double flops = 0;
  for (size_t i = 0; i < graph_.nodes.size(); ++i) {
    if (convs_[i]) flops += convs_[i]->forward_flops(shapes_[size_t(graph_.nodes[i].inputs[0])]);
  }
  return flops;
}

}  // namespace meshinv::segment
