#include "core/train/uv_discriminator.h"

#include <doctest/doctest.h>

#include "core/train/uv_discriminators.h"
#include "tests/core/nn/gradient_check.h"
#include "tests/core/train/tiny_training.h"

using namespace meshinv;
using namespace meshinv::train;
using meshinv::test::check_directional_derivatives;
using meshinv::test::random_tensor;

namespace {

// L = Σ D(x)·upstream in inference mode (u, v held, as the gradient assumes).
double weighted_output(UvDiscriminator& d, const nn::Tensor& x, const std::vector<int64_t>& classes,
                       const nn::Tensor& upstream) {
  return meshinv::test::dot(d.forward(x, classes, false), upstream);
}

}  // namespace

TEST_CASE("positional channels are the cosines and sines of row and column angles") {
  const nn::Tensor p = positional_channels(8, 16);
  CHECK(p.at(0, 0, 0, 0) == doctest::Approx(1.0));
  CHECK(p.at(0, 1, 4, 0) == doctest::Approx(1.0));   // sin(π·4/8)
  CHECK(p.at(0, 2, 0, 0) == doctest::Approx(-1.0));  // cos(−π)
  CHECK(p.at(0, 3, 0, 4) == doctest::Approx(-1.0));  // sin(−π + π/2)
  CHECK(p.at(0, 2, 0, 8) == doctest::Approx(1.0));   // cos(0)
}

TEST_CASE("UV discriminators have the reference's output sizes and parameter counts") {
  std::mt19937 rng(1);
  // d1 of method-reference §2.2: 4+4 channels at 512² → 1 × 32 × 32, 2.88 M parameters with
  // the projection embedding of the 200 CUB classes.
  constexpr int kClasses = 200;
  UvDiscriminator d1("d1", 4, {{4, 2, 64}, {4, 2, 128}, {4, 2, 256}, {4, 2, 512}}, kClasses, rng);
  // d3: the same input pooled to 128² → 1 × 16 × 16; d2 (mesh): 11 channels at 32² → 8 × 8.
  UvDiscriminator d3("d3", 4, {{5, 1, 64}, {4, 2, 128}, {4, 2, 256}, {4, 2, 512}}, kClasses, rng);
  UvDiscriminator d2("d2", 7, {{5, 1, 64}, {4, 2, 128}, {4, 2, 256}}, kClasses, rng);
  CHECK(d1.parameter_count() == doctest::Approx(2.88e6).epsilon(0.005));
  CHECK(d3.parameter_count() == doctest::Approx(2.88e6).epsilon(0.005));
  CHECK(d2.parameter_count() == doctest::Approx(0.73e6).epsilon(0.005));
  CHECK(d3.forward(random_tensor({1, 4, 128, 128}, rng), {7}, true).shape() ==
        nn::Shape{1, 1, 16, 16});
  CHECK(d2.forward(random_tensor({1, 7, 32, 32}, rng), {7}, true).shape() == nn::Shape{1, 1, 8, 8});
}

TEST_CASE(
    "uv_discriminator_backward matches central differences (input, W_orig, bias, projection)") {
  std::mt19937 rng(3);
  UvDiscriminator d("d", 3, {{5, 1, 4}, {4, 2, 6}}, 3, rng);
  nn::Tensor x = random_tensor({2, 3, 16, 16}, rng);
  const std::vector<int64_t> classes = {2, 0};
  // Power iterations until σ is near the top singular value (after one from random u, v it can
  // be near zero, where W/σ is too curved for central differences); then u, v stay.
  for (int i = 0; i < 20; ++i) d.forward(x, classes, true);
  const nn::Tensor upstream = random_tensor(d.forward(x, classes, false).shape(), rng);
  for (nn::Parameter* p : d.parameters()) p->gradient.set_zero();
  d.forward(x, classes, false);
  nn::Tensor dx;
  d.backward(upstream, &dx, true);
  const auto loss = [&] { return weighted_output(d, x, classes, upstream); };
  // A dense random step moves every pre-activation, and each one crossing a LeakyReLU kink adds
  // an error proportional to the step (seen: ~8 % of ‖g‖ at 1e-3, ~1 % at 1e-4, so not a
  // systematic error); 3 % at 1e-4 leaves room for that and still catches a wrong term.
  constexpr double kKinkTolerance = 3e-2;
  check_directional_derivatives("input", x, dx, loss, rng, 1e-4f, kKinkTolerance);
  for (nn::Parameter* p : d.parameters()) {
    const nn::Tensor analytic = p->gradient;
    check_directional_derivatives(p->name, p->value, analytic, loss, rng, 1e-4f, kKinkTolerance);
  }
}

TEST_CASE("the UV discriminator set: α-pooled masks and input gradients of both inputs") {
  std::mt19937 rng(5);
  const TrainingConfig config = test::tiny_training_config();
  UvDiscriminators uv(config, 0, rng);
  nn::Tensor textured = random_tensor({2, 4, 64, 64}, rng);
  for (int b = 0; b < 2; ++b) {
    for (Eigen::Index i = 0; i < textured.plane_size(); ++i) {
      textured.plane(b, 3)[i] = (i % 7) < 3 ? 1.0f : 0.0f;
    }
  }
  nn::Tensor mesh = random_tensor({2, 3, 32, 32}, rng, 0.1f);
  for (int i = 0; i < 20; ++i) uv.forward(textured, mesh, {}, true);  // σ near its limit
  CHECK(uv.output(0).shape() == nn::Shape{2, 1, 8, 8});
  CHECK(uv.output(1).shape() == nn::Shape{2, 1, 8, 8});
  CHECK(uv.weight(0) == doctest::Approx(0.5));  // below 512²: equal weights
  CHECK(uv.mask(0).at(0, 0, 0, 0) == doctest::Approx(3.0 / 7).epsilon(0.05));
  std::array<nn::Tensor, 2> upstream = {random_tensor(uv.output(0).shape(), rng),
                                        random_tensor(uv.output(1).shape(), rng)};
  const auto loss = [&] {
    uv.forward(textured, mesh, {}, false);
    return meshinv::test::dot(uv.output(0), upstream[0]) +
           meshinv::test::dot(uv.output(1), upstream[1]);
  };
  loss();
  nn::Tensor d_textured, d_mesh;
  uv.backward(upstream, &d_textured, &d_mesh, false);
  // LeakyReLU kinks: see the single discriminator's test.
  check_directional_derivatives("textured", textured, d_textured, loss, rng, 1e-4f, 3e-2);
  check_directional_derivatives("mesh map", mesh, d_mesh, loss, rng, 1e-4f, 3e-2);
}
