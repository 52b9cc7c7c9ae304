#include "core/nn/batch_norm.h"

#include <doctest/doctest.h>

#include "core/nn/conditional_batch_norm.h"
#include "core/nn/instance_norm.h"
#include "tests/core/nn/gradient_check.h"

using namespace meshinv;
using namespace meshinv::nn;

TEST_CASE("batch norm normalises with batch statistics in training and running ones at inference") {
  std::mt19937 rng(6);
  BatchNorm norm("bn", 3, false);
  Tensor x = test::random_tensor({4, 3, 5, 6}, rng, 2.0f);
  x.flat().array() += 1.5f;
  norm.training = true;
  Tensor y;
  norm.forward(x, y);
  for (int c = 0; c < 3; ++c) {
    double sum = 0, squares = 0;
    for (int b = 0; b < 4; ++b) {
      for (int i = 0; i < 30; ++i)
        sum += y.plane(b, c)[i], squares += double(y.plane(b, c)[i]) * y.plane(b, c)[i];
    }
    CHECK(sum / 120 == doctest::Approx(0).epsilon(1e-5).scale(1));
    CHECK(squares / 120 == doctest::Approx(1).epsilon(1e-3));
    // Running statistics moved by momentum 0.1 from (0, 1) towards the batch's.
    CHECK(norm.running_mean.data()[c] != 0.0f);
  }
  norm.training = false;
  norm.running_mean.flat() << 1, 2, 3;
  norm.running_var.flat() << 4, 0.25f, 1;
  norm.forward(x, y);
  CHECK(y.at(1, 1, 2, 3) == doctest::Approx((x.at(1, 1, 2, 3) - 2) / std::sqrt(0.25 + 1e-5)));
}

TEST_CASE("batch_norm_backward matches central differences in training and at inference") {
  std::mt19937 rng(7);
  for (const bool training : {true, false}) {
    INFO("training " << training);
    BatchNorm norm("bn", 4, true);
    test::fill_normal(norm.weight.value, rng);
    test::fill_normal(norm.bias.value, rng);
    norm.running_var.flat().setConstant(0.7f);
    norm.training = training;
    Tensor x = test::random_tensor({3, 4, 5, 7}, rng);
    Tensor y, dx;
    norm.forward(x, y);
    const Tensor upstream = test::random_tensor(y.shape(), rng);
    norm.backward(upstream, dx, true);
    const auto loss = [&] {
      Tensor out;
      norm.forward(x, out);
      return test::dot(out, upstream);
    };
    test::check_directional_derivatives("input", x, dx, loss, rng);
    const Tensor dw = norm.weight.gradient, db = norm.bias.gradient;
    test::check_directional_derivatives("weight", norm.weight.value, dw, loss, rng);
    test::check_directional_derivatives("bias", norm.bias.value, db, loss, rng);
  }
}

TEST_CASE("conditional_batch_norm_backward matches central differences for x code and weights") {
  std::mt19937 rng(8);
  for (const bool training : {true, false}) {
    INFO("training " << training);
    ConditionalBatchNorm norm("blk1.norm1", 5, 9);
    for (Parameter* p : norm.parameters()) test::fill_normal(p->value, rng, 0.3f);
    test::fill_normal(norm.norm.running_mean, rng, 0.1f);
    norm.norm.running_var.flat().setConstant(0.9f);
    norm.set_training(training);
    Tensor x = test::random_tensor({3, 5, 4, 6}, rng);
    Tensor code = test::random_tensor({3, 9, 1, 1}, rng);
    Tensor y, dx, dcode(3, 9);
    dcode.set_zero();
    norm.forward(x, code, y);
    const Tensor upstream = test::random_tensor(y.shape(), rng);
    norm.backward(upstream, dx, dcode, true);
    const auto loss = [&] {
      Tensor out;
      norm.forward(x, code, out);
      return test::dot(out, upstream);
    };
    test::check_directional_derivatives("input", x, dx, loss, rng);
    test::check_directional_derivatives("code", code, dcode, loss, rng);
    for (Parameter* p : norm.parameters()) {
      const Tensor gradient = p->gradient;
      test::check_directional_derivatives(p->name, p->value, gradient, loss, rng);
    }
  }
}

TEST_CASE("instance_norm_backward matches central differences") {
  std::mt19937 rng(9);
  InstanceNorm norm;
  Tensor x = test::random_tensor({2, 3, 6, 5}, rng, 3.0f);
  Tensor y, dx;
  norm.forward(x, y);
  CHECK(Eigen::Map<const Eigen::VectorXf>(y.plane(1, 2), 30).mean() == doctest::Approx(0).scale(1));
  const Tensor upstream = test::random_tensor(y.shape(), rng);
  norm.backward(upstream, dx);
  const auto loss = [&] {
    Tensor out;
    norm.forward(x, out);
    return test::dot(out, upstream);
  };
  test::check_directional_derivatives("input", x, dx, loss, rng);
}
