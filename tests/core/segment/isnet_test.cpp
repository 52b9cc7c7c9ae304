#include "core/segment/isnet.h"

#include <doctest/doctest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/nn/activations.h"
#include "core/nn/pooling.h"
#include "core/nn/resize_bilinear.h"
#include "core/nn/safetensors.h"
#include "core/segment/default_segmenter.h"
#include "geometry/error.h"
#include "tests/core/nn/gradient_check.h"
#include "tests/test_support.h"

using namespace meshinv;
using namespace meshinv::nn;
using nlohmann::json;

namespace {

// A small graph in the converter's format, IS-Net's layer kinds in an RSU-like shape: value 0 is
// the 1 × 3 × 9 × 9 input; conv a (3→4, ReLU) → 1; ceil pool → 2 (5 × 5); dilated conv b
// (4→4, dilation 2, ReLU) → 3; resize to 9 × 9 → 4; concat(4, 1) → 5; conv c (8→4) → 6;
// add(6, 1) → 7; conv d (4→1) → 8; sigmoid → 9.
json small_graph() {
  const auto conv = [](const char* name, int in, int out, int dilation, bool relu) {
    return json{{"op", "conv"},
                {"name", name},
                {"inputs", {in}},
                {"output", out},
                {"weight", std::string(name) + ".weight"},
                {"bias", std::string(name) + ".bias"},
                {"stride", 1},
                {"padding", dilation},
                {"dilation", dilation},
                {"relu", relu}};
  };
  json nodes = json::array();
  nodes.push_back(conv("a", 0, 1, 1, true));
  nodes.push_back({{"op", "max_pool"},
                   {"name", "pool"},
                   {"inputs", {1}},
                   {"output", 2},
                   {"kernel", 2},
                   {"stride", 2},
                   {"ceil", true}});
  nodes.push_back(conv("b", 2, 3, 2, true));
  nodes.push_back(
      {{"op", "resize"}, {"name", "up"}, {"inputs", {3}}, {"output", 4}, {"size", {9, 9}}});
  nodes.push_back({{"op", "concat"}, {"name", "cat"}, {"inputs", {4, 1}}, {"output", 5}});
  nodes.push_back(conv("c", 5, 6, 1, false));
  nodes.push_back({{"op", "add"}, {"name", "sum"}, {"inputs", {6, 1}}, {"output", 7}});
  nodes.push_back(conv("d", 7, 8, 1, false));
  nodes.push_back({{"op", "sigmoid"}, {"name", "out"}, {"inputs", {8}}, {"output", 9}});
  return {
      {"values", 10}, {"input", 0}, {"input_shape", {1, 3, 9, 9}}, {"output", 9}, {"nodes", nodes}};
}

struct SmallWeights {
  Tensor a_w{4, 3, 3, 3}, a_b{4, 1}, b_w{4, 4, 3, 3}, b_b{4, 1}, c_w{4, 8, 3, 3}, c_b{4, 1},
      d_w{1, 4, 3, 3}, d_b{1, 1};
  explicit SmallWeights(std::mt19937& rng) {
    for (Tensor* t : {&a_w, &a_b, &b_w, &b_b, &c_w, &c_b, &d_w, &d_b})
      test::fill_normal(*t, rng, 0.4f);
  }
  std::vector<SafetensorsTensor> tensors() const {
    return {{"a.weight", {4, 3, 3, 3}, &a_w}, {"a.bias", {4}, &a_b},
            {"b.weight", {4, 4, 3, 3}, &b_w}, {"b.bias", {4}, &b_b},
            {"c.weight", {4, 8, 3, 3}, &c_w}, {"c.bias", {4}, &c_b},
            {"d.weight", {1, 4, 3, 3}, &d_w}, {"d.bias", {1}, &d_b}};
  }
};

void write_model(const std::string& path, const json& graph, const SmallWeights& weights,
                 const std::string& architecture = segment::kIsNetArchitecture) {
  write_safetensors(path, {{"architecture", architecture}, {"graph", graph.dump()}},
                    weights.tensors());
}

// One layer of the small graph, run directly.
Tensor conv(const Tensor& x, const Tensor& w, const Tensor& b, int dilation, bool relu) {
  Conv2dOptions options;
  options.pad_h = options.pad_w = options.dilation_h = options.dilation_w = dilation;
  Conv2d layer("layer", w.c(), w.n(), options);
  layer.weight.value = w;
  layer.bias.value = b;
  Tensor y;
  layer.forward(x, y);
  if (relu) nn::relu(y, y);
  return y;
}

void check_message(const std::function<void()>& load, const std::string& path,
                   const std::string& expected) {
  INFO("expected: " << expected);
  try {
    load();
    FAIL("accepted");
  } catch (const Error& e) {
    INFO("message: " << e.what());
    CHECK(std::string(e.what()).find(path) != std::string::npos);
    CHECK(std::string(e.what()).find(expected) != std::string::npos);
  }
}

}  // namespace

TEST_CASE("IS-Net runs the file's graph as the layers composed by hand, buffers reused") {
  const test::ScratchFolder folder;
  std::mt19937 rng(40);
  const SmallWeights w(rng);
  write_model(folder.file("small.safetensors"), small_graph(), w);
  segment::IsNet net(folder.file("small.safetensors"));
  CHECK(net.input_shape() == Shape{1, 3, 9, 9});
  CHECK(net.output_shape() == Shape{1, 1, 9, 9});

  const Tensor x = test::random_tensor({1, 3, 9, 9}, rng);
  const Tensor a = conv(x, w.a_w, w.a_b, 1, true);
  Tensor pooled, up, cat(1, 8, 9, 9), out;
  max_pool(a, 2, 2, pooled, PoolRounding::ceil);
  resize_bilinear(conv(pooled, w.b_w, w.b_b, 2, true), 9, 9, up);
  std::copy(up.data(), up.data() + up.size(), cat.data());
  std::copy(a.data(), a.data() + a.size(), cat.data() + up.size());
  Tensor sum = conv(cat, w.c_w, w.c_b, 1, false);
  sum.flat() += a.flat();
  sigmoid(conv(sum, w.d_w, w.d_b, 1, false), out);

  const Tensor first = net.forward(x);
  REQUIRE(first.shape() == out.shape());
  CHECK((first.flat() - out.flat()).cwiseAbs().maxCoeff() < 1e-6f);
  // A second photo through the same buffers, then the first again: the same answer.
  const Tensor other = test::random_tensor({1, 3, 9, 9}, rng);
  CHECK((net.forward(other).flat() - first.flat()).cwiseAbs().maxCoeff() > 1e-4f);
  CHECK(net.forward(x).flat() == first.flat());
  // Ten values of up to 8 × 81 floats share fewer buffers than one each.
  Eigen::Index all_values = 0;
  for (const Shape& s : {Shape{1, 4, 9, 9}, Shape{1, 4, 5, 5}, Shape{1, 4, 5, 5}, Shape{1, 4, 9, 9},
                         Shape{1, 8, 9, 9}, Shape{1, 4, 9, 9}, Shape{1, 4, 9, 9}, Shape{1, 1, 9, 9},
                         Shape{1, 1, 9, 9}})
    all_values += s.count();
  CHECK(net.buffer_floats() < all_values);
  CHECK(net.forward_flops() ==
        doctest::Approx(2.0 * 81 * 9 * (3 * 4 + 8 * 4 + 4 * 1) + 2.0 * 25 * 9 * 4 * 4));
  CHECK_THROWS_WITH_AS(net.forward(Tensor(1, 3, 8, 9)), doctest::Contains("segmenter input"),
                       Error);
}

TEST_CASE("IS-Net refuses missing, foreign, truncated and malformed model files by name") {
  const test::ScratchFolder folder;
  std::mt19937 rng(41);
  const SmallWeights w(rng);
  const std::string path = folder.file("model.safetensors");
  const auto load = [&] { segment::IsNet net(path); };

  check_message(load, path, "scripts/fetch-segmenter.sh");
  write_model(path, small_graph(), w, "convmesh_generator");
  check_message(load, path, "not a segmenter model (architecture \"convmesh_generator\"");
  write_model(path, small_graph(), w);
  std::filesystem::resize_file(path, std::filesystem::file_size(path) - 10);
  check_message(load, path, "truncated");

  json graph = small_graph();
  graph["nodes"][1]["op"] = "gelu";
  write_model(path, graph, w);
  check_message(load, path, "node 1 (pool): op \"gelu\" is not one meshinv's IS-Net runs");
  graph = small_graph();
  graph["nodes"][2]["inputs"] = {5};
  write_model(path, graph, w);
  check_message(load, path, "b reads value 5 before any node writes it");
  graph = small_graph();
  graph["nodes"][5]["inputs"] = {4};  // 4 channels into conv c's 8-channel kernel
  write_model(path, graph, w);
  check_message(load, path, "c: weight \"c.weight\" has shape (4, 8, 3, 3)");
  graph = small_graph();
  graph["nodes"][4]["inputs"] = {2, 1};  // 5 × 5 beside 9 × 9
  write_model(path, graph, w);
  check_message(load, path, "cat: concatenates");
  graph = small_graph();
  graph["nodes"][2]["dilation"] = 0;
  write_model(path, graph, w);
  check_message(load, path, "\"dilation\" = 0 is not an integer in [1, 1024]");
  graph = small_graph();
  graph["nodes"].erase(graph["nodes"].size() - 1);
  write_model(path, graph, w);
  check_message(load, path, "no node writes the output value 9");
  write_safetensors(path,
                    {{"architecture", segment::kIsNetArchitecture}, {"graph", "{\"values\": 3"}},
                    w.tensors());
  check_message(load, path, "segmenter graph is not valid JSON");
  // A tensor the graph does not use is an error too: the file is not the one the graph describes.
  graph = small_graph();
  std::vector<SafetensorsTensor> extra = w.tensors();
  extra.push_back({"unused.bias", {4}, &w.a_b});
  write_safetensors(path, {{"architecture", segment::kIsNetArchitecture}, {"graph", graph.dump()}},
                    extra);
  check_message(load, path, "unexpected tensor \"unused.bias\"");
}

TEST_CASE("the default segmenter is MESHINV_SEGMENTER when set, else a path naming the fetch") {
  const test::ScratchFolder folder;
  const std::string path = folder.file("isnet.safetensors");
  setenv(segment::kSegmenterEnvironmentVariable, path.c_str(), 1);
  check_message([] { segment::default_segmenter_path(); }, path, "no such segmentation model");
  std::mt19937 rng(42);
  write_model(path, small_graph(), SmallWeights(rng));
  CHECK(segment::default_segmenter_path() == path);
  CHECK(segment::default_segmenter_candidates().front() == path);
  unsetenv(segment::kSegmenterEnvironmentVariable);
  const std::vector<std::string> candidates = segment::default_segmenter_candidates();
  REQUIRE(candidates.size() == 2);
  CHECK(candidates.back().find("data/models/isnet.safetensors") != std::string::npos);
  if (!std::filesystem::exists(candidates[0]) && !std::filesystem::exists(candidates[1])) {
    CHECK_THROWS_WITH_AS(segment::default_segmenter_path(),
                         doctest::Contains("run scripts/fetch-segmenter.sh"), Error);
  }
}
