#include "core/train/fitted_template.h"

#include <doctest/doctest.h>

#include <fstream>

#include "geometry/error.h"
#include "tests/test_support.h"

using namespace meshinv;
using namespace meshinv::train;

namespace {

void write_report(const std::string& folder, const std::string& text) {
  std::filesystem::create_directories(folder);
  std::ofstream(folder + "/report.json") << text;
}

}  // namespace

TEST_CASE("a pseudo-GT set's template is the one its report.json records, none without it") {
  test::ScratchFolder folder;
  CHECK_FALSE(pseudogt_template_rings(folder.file("none")).has_value());
  write_report(folder.file("cub"), R"({"template_rings": 16, "items": 3})");
  CHECK(pseudogt_template_rings(folder.file("cub")) == 16);
  write_report(folder.file("unrecorded"), R"({"items": 3})");
  CHECK_FALSE(pseudogt_template_rings(folder.file("unrecorded")).has_value());
}

TEST_CASE("a broken report.json is an error naming it") {
  test::ScratchFolder folder;
  write_report(folder.file("bad"), "{not json");
  CHECK_THROWS_WITH_AS(pseudogt_template_rings(folder.file("bad")),
                       doctest::Contains("bad/report.json: is not valid JSON"), Error);
  write_report(folder.file("text"), R"({"template_rings": "31"})");
  CHECK_THROWS_WITH_AS(pseudogt_template_rings(folder.file("text")),
                       doctest::Contains("text/report.json: template_rings is not an integer"),
                       Error);
}

TEST_CASE("training on another template than the set's is refused") {
  CHECK_NOTHROW(check_template_rings("pgt", std::nullopt, 31));
  CHECK_NOTHROW(check_template_rings("pgt", 16, 16));
  CHECK_THROWS_WITH_AS(check_template_rings("pgt", 16, 31),
                       doctest::Contains("pgt/report.json: the pseudo-GT meshes were fitted on the "
                                         "16-ring template; --rings 31 would train on another"),
                       Error);
}
