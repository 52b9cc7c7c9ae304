#include "core/prior/template_rings.h"

#include <doctest/doctest.h>

#include "core/prior/generator_config.h"
#include "geometry/error.h"

using namespace meshinv;

TEST_CASE("template rings are the CUB or the car template's, else an error naming the source") {
  CHECK(prior::checked_template_rings(prior::kCubTemplateRings, "option --rings") == 16);
  CHECK(prior::checked_template_rings(prior::kCarTemplateRings, "option --rings") == 31);
  CHECK_THROWS_WITH_AS(prior::checked_template_rings(17, "option --rings"),
                       "option --rings must be 16 (CUB) or 31 (cars), got 17", Error);
  CHECK_THROWS_AS(prior::checked_template_rings(0, "the model's rings"), Error);
}
