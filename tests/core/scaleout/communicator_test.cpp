#include "core/scaleout/communicator.h"

#include <doctest/doctest.h>

#include <vector>

#include "core/scaleout/launched_communicator.h"
#include "core/scaleout/rank_agreement.h"
#include "geometry/error.h"

using namespace meshinv;
using namespace meshinv::scaleout;

TEST_CASE("one process: sums are the values, agreement is trivial, and the sums are counted") {
  SingleProcessCommunicator one;
  CHECK(one.rank() == 0);
  CHECK(one.size() == 1);
  std::vector<float> values = {1.5f, -2.0f};
  std::vector<double> doubles = {3.0};
  one.all_reduce_sum(values.data(), values.size());
  one.all_reduce_sum(doubles.data(), doubles.size());
  CHECK(values == std::vector<float>{1.5f, -2.0f});
  CHECK(doubles[0] == 3.0);
  CHECK(one.counters().reductions == 2);
  CHECK(one.counters().bytes == 2 * 4 + 8);
  CHECK(ranks_where(one, true) == std::vector<int>{0});
  CHECK(ranks_where(one, false).empty());
  CHECK(ranks_differing_from_first(one, "--seed 1").empty());
}

TEST_CASE("the launched communicator: one process unless mpirun started more") {
  const auto environment = [](const std::string& size) {
    return [size](const std::string& name) -> std::optional<std::string> {
      if (name == "OMPI_COMM_WORLD_SIZE" && !size.empty()) return size;
      return std::nullopt;
    };
  };
  CHECK(launched_communicator(environment(""))->size() == 1);
  CHECK(launched_communicator(environment("1"))->size() == 1);
  if (!built_with_mpi()) {
    CHECK_THROWS_WITH_AS(launched_communicator(environment("2")),
                         doctest::Contains("built without MPI"), Error);
  }
}
