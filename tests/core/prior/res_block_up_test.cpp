#include "core/prior/res_block_up.h"

#include <doctest/doctest.h>

#include <tuple>

#include "core/nn/activations.h"
#include "tests/core/nn/gradient_check.h"

using namespace meshinv;
using namespace meshinv::prior;

// A step of 1e-4 balances float rounding against crossing LeakyReLU kinks (with the slope set to
// 1 the same checks agree to 5e-3); 2 % relative to ‖gradient‖ allows for a crossing or two.
TEST_CASE("res_block_up backward matches central differences with and without a shortcut conv") {
  std::mt19937 rng(20);
  for (const bool training : {false, true}) {
    for (const auto& [cin, cout] : {std::pair{5, 5}, std::pair{6, 4}}) {
      INFO("training " << training << ", " << cin << " -> " << cout);
      ResBlockUp block("blk", cin, cout, 7);
      for (nn::Parameter* p : block.parameters()) test::fill_normal(p->value, rng, 0.3f);
      block.norm1.norm.running_var.flat().setConstant(0.9f);
      block.norm2.norm.running_var.flat().setConstant(1.1f);
      block.set_training(training);
      nn::Tensor x = test::random_tensor({3, cin, 6, 4}, rng);
      nn::Tensor code = test::random_tensor({3, 7, 1, 1}, rng);
      nn::Tensor y, dx, dcode(3, 7);
      dcode.set_zero();
      block.forward(x, code, y);
      const nn::Tensor upstream = test::random_tensor(y.shape(), rng);
      block.backward(upstream, dx, dcode, true);
      const auto loss = [&] {
        nn::Tensor out;
        block.forward(x, code, out);
        return test::dot(out, upstream);
      };
      test::check_directional_derivatives("input", x, dx, loss, rng, 1e-4f, 2e-2);
      test::check_directional_derivatives("code", code, dcode, loss, rng, 1e-4f, 2e-2);
      for (nn::Parameter* p : block.parameters()) {
        const nn::Tensor gradient = p->gradient;
        test::check_directional_derivatives(p->name, p->value, gradient, loss, rng, 1e-4f, 2e-2, 1);
      }
    }
  }
}

namespace {

// ResBlockUp::forward and the VJP as separate passes: each convolution's plain output, then
// CBN, LeakyReLU and the residual add, and backward through the general CBN backward — what the
// fused inference epilogue must reproduce.
struct SeparatePasses {
  explicit SeparatePasses(ResBlockUp& layers) : block(layers) {}

  ResBlockUp& block;
  nn::Tensor hidden1, activated1, hidden2, activated2, gradient, normalized_gradient,
      hidden_gradient, shortcut_gradient;

  void forward(const nn::Tensor& x, const nn::Tensor& code, nn::Tensor& y) {
    block.conv1.forward(x, hidden1);
    block.norm1.forward(hidden1, code, activated1);
    nn::leaky_relu(activated1, nn::kLeakyReluSlope, activated1);
    block.conv2.forward(activated1, hidden2);
    block.norm2.forward(hidden2, code, activated2);
    nn::leaky_relu(activated2, nn::kLeakyReluSlope, activated2);
    y = activated2;
    if (block.shortcut) {
      nn::Tensor shortcut;
      block.shortcut->forward(x, shortcut);
      y.flat() += shortcut.flat();
    } else {
      y.flat() += x.flat();
    }
  }
  void backward(const nn::Tensor& dy, nn::Tensor& dx, nn::Tensor& code_gradient) {
    nn::leaky_relu_backward(activated2, dy, nn::kLeakyReluSlope, gradient);
    block.norm2.backward(gradient, normalized_gradient, code_gradient, false);
    block.conv2.backward(normalized_gradient, &hidden_gradient, false);
    nn::leaky_relu_backward(activated1, hidden_gradient, nn::kLeakyReluSlope, gradient);
    block.norm1.backward(gradient, normalized_gradient, code_gradient, false);
    block.conv1.backward(normalized_gradient, &dx, false);
    if (block.shortcut) {
      block.shortcut->backward(dy, &shortcut_gradient, false);
      dx.flat() += shortcut_gradient.flat();
    } else {
      dx.flat() += dy.flat();
    }
  }
};

}  // namespace

// Channel counts and planes large enough for the Winograd path (≥ 16 channels, ≥ 64 × 32), sides
// that are not multiples of the 4 × 4 tile, batches > 1; with and without a shortcut conv.
TEST_CASE("res_block_up fused inference epilogue equals the separate passes, forward and VJP") {
  std::mt19937 rng(21);
  const int code_size = 9;
  for (const auto& [cin, cout, shape] :
       {std::tuple{64, 32, nn::Shape{2, 64, 65, 34}}, std::tuple{16, 16, nn::Shape{3, 16, 66, 33}},
        std::tuple{16, 32, nn::Shape{2, 16, 33, 67}}}) {
    INFO(cin << " -> " << cout << ", input " << shape.to_string());
    ResBlockUp fused("blk", cin, cout, code_size), separate("blk", cin, cout, code_size);
    const std::vector<nn::Parameter*> parameters = fused.parameters();
    const std::vector<nn::Parameter*> copies = separate.parameters();
    for (size_t i = 0; i < parameters.size(); ++i) {
      test::fill_normal(parameters[i]->value, rng, 0.3f);
      copies[i]->value = parameters[i]->value;
    }
    for (ResBlockUp* block : {&fused, &separate}) {
      block->norm1.norm.running_mean.flat().setConstant(0.1f);
      block->norm1.norm.running_var.flat().setConstant(0.9f);
      block->norm2.norm.running_mean.flat().setConstant(-0.2f);
      block->norm2.norm.running_var.flat().setConstant(1.1f);
    }
    REQUIRE(fused.conv1.fuses_epilogue(shape));
    REQUIRE(fused.conv2.fuses_epilogue(fused.conv1.output_shape(shape)));
    const nn::Tensor x = test::random_tensor(shape, rng);
    const nn::Tensor code = test::random_tensor({shape.n, code_size, 1, 1}, rng);
    nn::Tensor y, expected_y, dx, expected_dx;
    nn::Tensor code_gradient(shape.n, code_size), expected_code_gradient(shape.n, code_size);
    code_gradient.set_zero();
    expected_code_gradient.set_zero();
    SeparatePasses reference(separate);
    fused.forward(x, code, y);
    reference.forward(x, code, expected_y);
    CHECK(test::max_relative_difference(y, expected_y) <= 1e-6f);
    const nn::Tensor dy = test::random_tensor(y.shape(), rng);
    fused.backward(dy, dx, code_gradient, false);
    reference.backward(dy, expected_dx, expected_code_gradient);
    CHECK(test::max_relative_difference(dx, expected_dx) <= 2e-5f);
    CHECK(test::max_relative_difference(code_gradient, expected_code_gradient) <= 1e-5f);
  }
}
