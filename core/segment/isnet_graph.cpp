#include "core/segment/isnet_graph.h"

#include <map>
#include <nlohmann/json.hpp>

#include "geometry/error.h"

namespace meshinv::segment {
namespace {

// Bounds that no sane graph reaches and that keep every size computation inside int.
constexpr int kMaxValues = 1 << 20;
constexpr int kMaxExtent = 1 << 15;

const std::map<std::string, IsNetOp>& op_names() {
  static const std::map<std::string, IsNetOp> names = {
      {"conv", IsNetOp::conv},      {"relu", IsNetOp::relu},     {"max_pool", IsNetOp::max_pool},
      {"resize", IsNetOp::resize},  {"concat", IsNetOp::concat}, {"add", IsNetOp::add},
      {"sigmoid", IsNetOp::sigmoid}};
  return names;
}

class Reader {
 public:
  Reader(const nlohmann::json& object, std::string where, const std::string& label)
      : object_(object), where_(std::move(where)), label_(label) {}

  [[noreturn]] void fail(const std::string& problem) const {
    throw file_error(label_, "segmenter graph: " + where_ + problem);
  }
  const nlohmann::json& field(const char* key) const {
    if (!object_.is_object() || !object_.contains(key)) fail(std::string("no \"") + key + "\"");
    return object_[key];
  }
  int integer(const char* key, int minimum, int maximum) const {
    const nlohmann::json& value = field(key);
    if (!value.is_number_integer() || value.get<int64_t>() < minimum ||
        value.get<int64_t>() > maximum) {
      fail(std::string("\"") + key + "\" = " + value.dump() + " is not an integer in [" +
           std::to_string(minimum) + ", " + std::to_string(maximum) + "]");
    }
    return value.get<int>();
  }
  std::string text(const char* key) const {
    const nlohmann::json& value = field(key);
    if (!value.is_string()) fail(std::string("\"") + key + "\" is not a string");
    return value.get<std::string>();
  }
  bool flag(const char* key) const {
    const nlohmann::json& value = field(key);
    if (!value.is_boolean()) fail(std::string("\"") + key + "\" is not true or false");
    return value.get<bool>();
  }
  std::vector<int> integers(const char* key, int minimum, int maximum) const {
    const nlohmann::json& value = field(key);
    if (!value.is_array()) fail(std::string("\"") + key + "\" is not an array");
    std::vector<int> result;
    for (const nlohmann::json& entry : value) {
      if (!entry.is_number_integer() || entry.get<int64_t>() < minimum ||
          entry.get<int64_t>() > maximum) {
        fail(std::string("\"") + key + "\" holds " + entry.dump() + ", not an integer in [" +
             std::to_string(minimum) + ", " + std::to_string(maximum) + "]");
      }
      result.push_back(entry.get<int>());
    }
    return result;
  }

 private:
  const nlohmann::json& object_;
  std::string where_;
  const std::string& label_;
};

IsNetNode parse_node(const nlohmann::json& entry, size_t index, int values,
                     const std::string& label) {
  const std::string where = "node " + std::to_string(index);
  std::string name;
  if (entry.is_object() && entry.contains("name") && entry["name"].is_string())
    name = entry["name"].get<std::string>();
  const Reader node(entry, where + (name.empty() ? "" : " (" + name + ")") + ": ", label);
  IsNetNode result;
  result.name = name.empty() ? where : name;
  const std::string op = node.text("op");
  const auto it = op_names().find(op);
  if (it == op_names().end()) {
    node.fail("op \"" + op +
              "\" is not one meshinv's IS-Net runs (conv, relu, max_pool, resize, concat, add, "
              "sigmoid): convert the model with this version's tools/convert_isnet.py");
  }
  result.op = it->second;
  result.inputs = node.integers("inputs", 0, values - 1);
  result.output = node.integer("output", 0, values - 1);
  const size_t wanted = result.op == IsNetOp::add ? 2 : result.op == IsNetOp::concat ? 0 : 1;
  if ((wanted == 0 && result.inputs.size() < 2) || (wanted > 0 && result.inputs.size() != wanted))
    node.fail("wrong number of inputs (" + std::to_string(result.inputs.size()) + ")");
  switch (result.op) {
    case IsNetOp::conv:
      result.weight = node.text("weight");
      result.bias = node.text("bias");
      result.stride = node.integer("stride", 1, 64);
      result.padding = node.integer("padding", 0, kMaxExtent);
      result.dilation = node.integer("dilation", 1, 1024);
      result.relu = node.flag("relu");
      break;
    case IsNetOp::max_pool:
      result.kernel = node.integer("kernel", 1, 64);
      result.stride = node.integer("stride", 1, 64);
      result.ceil = node.flag("ceil");
      break;
    case IsNetOp::resize: {
      const std::vector<int> size = node.integers("size", 1, kMaxExtent);
      if (size.size() != 2) node.fail("\"size\" must hold a height and a width");
      result.size_h = size[0];
      result.size_w = size[1];
      break;
    }
    default:
      break;
  }
  return result;
}

}  // namespace

IsNetGraph parse_isnet_graph(const std::string& text, const std::string& label) {
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw file_error(label, std::string("segmenter graph is not valid JSON (") + e.what() + ")");
  }
  const Reader top(json, "", label);
  IsNetGraph graph;
  graph.value_count = top.integer("values", 1, kMaxValues);
  graph.input = top.integer("input", 0, graph.value_count - 1);
  graph.output = top.integer("output", 0, graph.value_count - 1);
  const std::vector<int> shape = top.integers("input_shape", 1, kMaxExtent);
  if (shape.size() != 4) top.fail("\"input_shape\" must be N, C, H, W");
  graph.input_shape = {shape[0], shape[1], shape[2], shape[3]};
  const nlohmann::json& nodes = top.field("nodes");
  if (!nodes.is_array() || nodes.empty()) top.fail("\"nodes\" is not a non-empty array");

  std::vector<char> written(size_t(graph.value_count), 0);
  written[size_t(graph.input)] = 1;
  for (size_t i = 0; i < nodes.size(); ++i) {
    IsNetNode node = parse_node(nodes[i], i, graph.value_count, label);
    for (const int input : node.inputs) {
      if (!written[size_t(input)]) {
        throw file_error(label, "segmenter graph: " + node.name + " reads value " +
                                    std::to_string(input) + " before any node writes it");
      }
    }
    if (written[size_t(node.output)]) {
      throw file_error(label, "segmenter graph: " + node.name + " writes value " +
                                  std::to_string(node.output) + " a second time");
    }
    written[size_t(node.output)] = 1;
    graph.nodes.push_back(std::move(node));
  }
  if (graph.output == graph.input || !written[size_t(graph.output)])
    top.fail("no node writes the output value " + std::to_string(graph.output));
  return graph;
}

}  // namespace meshinv::segment
