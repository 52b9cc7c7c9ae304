#include "core/prior/class_rule.h"

#include <doctest/doctest.h>

#include "geometry/error.h"

using namespace meshinv;
using prior::resolve_class;

TEST_CASE("class rule: a class-conditional model needs a class in range, named by its source") {
  CHECK(resolve_class(5, 2, "--class") == 2);
  CHECK(resolve_class(5, 0, "--class") == 0);
  CHECK(resolve_class(5, 4, "--class") == 4);
  CHECK_THROWS_WITH_AS(resolve_class(5, std::nullopt, "--class"),
                       "the model is class-conditional: give --class in [0, 5)", Error);
  CHECK_THROWS_WITH_AS(resolve_class(5, 5, "--class"), "class 5 (--class) is out of range [0, 5)",
                       Error);
  CHECK_THROWS_WITH_AS(resolve_class(2, -1, "the class column"),
                       "class -1 (the class column) is out of range [0, 2)", Error);
}

TEST_CASE("class rule: a one-class model uses its class, an unconditional one takes none") {
  CHECK(resolve_class(1, std::nullopt, "--class") == 0);
  CHECK(resolve_class(1, 0, "--class") == 0);
  CHECK_THROWS_WITH_AS(resolve_class(1, 3, "--class"),
                       "the model has one class: --class must be 0 (or left out), got 3", Error);
  CHECK(resolve_class(0, std::nullopt, "--class") == std::nullopt);
  CHECK_THROWS_WITH_AS(resolve_class(0, 0, "--class"),
                       "the model is unconditional: --class does not apply", Error);
}
