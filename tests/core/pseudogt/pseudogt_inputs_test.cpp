// The --shape-fit word of every front end (core/pseudogt/pseudogt_inputs.h): read back what
// shape_fit_name writes, anything else refused naming the option and the text.
#include "core/pseudogt/pseudogt_inputs.h"

#include <doctest/doctest.h>

#include "geometry/error.h"

using namespace meshinv;
using namespace meshinv::pseudogt;

TEST_CASE("shape fit: the names read back, another word an error naming --shape-fit") {
  for (const ShapeFit fit : {ShapeFit::per_asset, ShapeFit::per_view}) {
    CHECK(parse_shape_fit(shape_fit_name(fit)) == fit);
  }
  CHECK(parse_shape_fit("per-view") == ShapeFit::per_view);
  CHECK_THROWS_WITH_AS(parse_shape_fit("per_asset"),
                       "--shape-fit must be per-asset or per-view, got 'per_asset'", Error);
}
