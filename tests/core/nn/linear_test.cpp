#include "core/nn/linear.h"

#include <doctest/doctest.h>

#include "core/nn/embedding.h"
#include "geometry/error.h"
#include "tests/core/nn/gradient_check.h"

using namespace meshinv;
using namespace meshinv::nn;

TEST_CASE("linear forward is x times W transposed plus b") {
  Linear fc("fc", 3, 2);
  fc.weight.value.flat() << 1, 2, 3, 4, 5, 6;
  fc.bias.value.flat() << 0.5f, -1;
  Tensor x(2, 3);
  x.flat() << 1, 0, -1, 2, 1, 0;
  Tensor y;
  fc.forward(x, y);
  CHECK(y.shape() == Shape{2, 2, 1, 1});
  CHECK(y.flat()[0] == doctest::Approx(-1.5));
  CHECK(y.flat()[1] == doctest::Approx(-3));
  CHECK(y.flat()[2] == doctest::Approx(4.5));
  CHECK(y.flat()[3] == doctest::Approx(12));
}

TEST_CASE("linear_backward matches central differences") {
  std::mt19937 rng(4);
  Linear fc("fc", 37, 23);
  test::fill_normal(fc.weight.value, rng, 0.3f);
  test::fill_normal(fc.bias.value, rng);
  Tensor x = test::random_tensor({5, 37, 1, 1}, rng);
  Tensor y, dx;
  fc.forward(x, y);
  const Tensor upstream = test::random_tensor(y.shape(), rng);
  fc.backward(upstream, &dx, true);
  const auto loss = [&] {
    Tensor out;
    fc.forward(x, out);
    return test::dot(out, upstream);
  };
  test::check_directional_derivatives("input", x, dx, loss, rng);
  const Tensor dw = fc.weight.gradient, db = fc.bias.gradient;
  test::check_directional_derivatives("weight", fc.weight.value, dw, loss, rng);
  test::check_directional_derivatives("bias", fc.bias.value, db, loss, rng);
  CHECK_THROWS_WITH_AS(fc.forward(Tensor(2, 36), y), doctest::Contains("fc.weight"), Error);
}

TEST_CASE("embedding looks up rows and embedding_backward adds to them") {
  std::mt19937 rng(5);
  Embedding table("emb_class", 7, 4);
  test::fill_normal(table.weight.value, rng);
  Tensor y;
  table.forward({3, 0, 3}, y);
  CHECK(y.rows().row(0) == table.weight.value.rows().row(3));
  CHECK(y.rows().row(1) == table.weight.value.rows().row(0));
  const Tensor upstream = test::random_tensor(y.shape(), rng);
  table.backward(upstream);
  const auto loss = [&] {
    Tensor out;
    table.forward({3, 0, 3}, out);
    return test::dot(out, upstream);
  };
  const Tensor gradient = table.weight.gradient;
  test::check_directional_derivatives("weight", table.weight.value, gradient, loss, rng);
  CHECK(gradient.rows().row(1).isZero());
  CHECK_THROWS_WITH_AS(table.forward({7}, y), doctest::Contains("emb_class.weight: index 7"),
                       Error);
  CHECK_THROWS_AS(table.forward({-1}, y), Error);
}
