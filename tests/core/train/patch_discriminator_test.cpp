#include "core/train/patch_discriminator.h"

#include <doctest/doctest.h>

#include "tests/core/nn/gradient_check.h"

using namespace meshinv;
using namespace meshinv::train;
using meshinv::test::check_directional_derivatives;
using meshinv::test::random_tensor;

TEST_CASE("the PatchGAN gives 30 × 30 for 256² and has pix2pix's parameter count") {
  std::mt19937 rng(1);
  PatchDiscriminator d("patch", 3, 64, rng);
  // NLayerDiscriminator(3, 64, 3) with InstanceNorm (convs with bias): 2,764,737 parameters.
  CHECK(d.parameter_count() == 2764737);
  CHECK(d.forward(random_tensor({1, 3, 256, 256}, rng)).shape() == nn::Shape{1, 1, 30, 30});
}

TEST_CASE("patch_discriminator_backward matches central differences") {
  std::mt19937 rng(2);
  PatchDiscriminator d("patch", 3, 4, rng);
  for (nn::Parameter* p : d.parameters()) {  // larger weights than N(0, 0.02): a stronger test
    for (float& w : p->value.flat()) w *= 10;
  }
  nn::Tensor x = random_tensor({2, 3, 32, 32}, rng);
  const nn::Tensor upstream = random_tensor(d.forward(x).shape(), rng);
  nn::Tensor dx;
  d.backward(upstream, &dx, true);
  const auto loss = [&] { return meshinv::test::dot(d.forward(x), upstream); };
  check_directional_derivatives("input", x, dx, loss, rng, 1e-4f, 1e-2);
  for (nn::Parameter* p : d.parameters()) {
    const nn::Tensor analytic = p->gradient;
    const bool before_norm = p->name == "patch.conv1.bias" || p->name == "patch.conv2.bias" ||
                             p->name == "patch.conv3.bias";
    if (before_norm) {
      // InstanceNorm subtracts each plane's mean: these biases have no effect, nor gradient.
      CHECK(analytic.flat().cwiseAbs().maxCoeff() < 1e-4f);
      continue;
    }
    // The output bias enters linearly: a large step is exact and rises above float rounding.
    const float step = p->name == "patch.conv4.bias" ? 1e-2f : 1e-4f;
    check_directional_derivatives(p->name, p->value, analytic, loss, rng, step, 1e-2);
  }
}
