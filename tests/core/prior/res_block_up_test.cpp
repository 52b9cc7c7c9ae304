#include "core/prior/res_block_up.h"

#include <doctest/doctest.h>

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
