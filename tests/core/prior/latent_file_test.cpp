#include "core/prior/latent_file.h"

#include <doctest/doctest.h>

#include <limits>

#include "geometry/error.h"
#include "geometry/npy.h"
#include "tests/test_support.h"

using namespace meshinv;

TEST_CASE("latent files of shape (D,) and (1, D) read as one code; others are refused by file") {
  test::ScratchFolder folder;
  const std::string vector = folder.file("vector.npy");
  write_npy(vector, {{3}, {0.5f, -1.25f, 999.0f}});
  const nn::Tensor z = prior::read_latent_file(vector, 3);
  CHECK(z.n() == 1);
  CHECK(z.size() == 3);
  CHECK(z.data()[1] == -1.25f);
  CHECK(z.data()[2] == 999.0f);
  const std::string row = folder.file("row.npy");
  write_npy(row, {{1, 3}, {0.5f, -1.25f, 999.0f}});
  CHECK(prior::read_latent_file(row, 3).flat() == z.flat());

  CHECK_THROWS_WITH_AS(
      prior::read_latent_file(vector, 4),
      (vector + ": latent code must have shape (4,) or (1, 4) for this model").c_str(), Error);
  const std::string two_rows = folder.file("two_rows.npy");
  write_npy(two_rows, {{2, 3}, std::vector<float>(6, 0.0f)});
  CHECK_THROWS_AS(prior::read_latent_file(two_rows, 3), Error);
  const std::string nan = folder.file("nan.npy");
  write_npy(nan, {{2}, {0.0f, std::numeric_limits<float>::quiet_NaN()}});
  CHECK_THROWS_WITH_AS(prior::read_latent_file(nan, 2),
                       (nan + ": latent code is not finite").c_str(), Error);
  const std::string far = folder.file("far.npy");
  write_npy(far, {{2}, {0.0f, -1001.0f}});
  CHECK_THROWS_WITH_AS(
      prior::read_latent_file(far, 2),
      (far + ": latent code component 1 is outside [-1000, 1000] (codes are drawn from N(0, I))")
          .c_str(),
      Error);
}
