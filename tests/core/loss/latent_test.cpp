#include "core/loss/latent.h"

#include <doctest/doctest.h>

#include <cmath>

#include "geometry/error.h"
#include "tests/support/finite_difference.h"

using namespace meshinv;
using namespace meshinv::loss;

TEST_CASE("latent loss: mean of z squared over two with gradient z over D") {
  Eigen::VectorXf z = Eigen::VectorXf::LinSpaced(64, -2.0f, 1.5f);
  const LatentValue v = latent_loss(z);
  CHECK(v.value == doctest::Approx(z.cast<double>().squaredNorm() / 128));
  for (int i = 0; i < 64; i += 9) {
    const double numeric =
        test::central_difference(z[i], 1.0f / 1024, [&] { return latent_loss(z).value; });
    CHECK(v.gradient[i] == doctest::Approx(numeric).epsilon(1e-5));
  }
  CHECK_THROWS_AS(latent_loss(Eigen::VectorXf()), Error);
  z[3] = std::nanf("");
  CHECK_THROWS_AS(latent_loss(z), Error);
}
