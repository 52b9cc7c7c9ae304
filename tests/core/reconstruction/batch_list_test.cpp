#include "core/reconstruction/batch_list.h"

#include <doctest/doctest.h>

#include <fstream>

#include "geometry/error.h"
#include "tests/test_support.h"

namespace meshinv::reconstruction {

namespace fs = std::filesystem;

TEST_CASE("read_batch_list: quoted paths, relative to the list; optional columns") {
  test::ScratchFolder scratch;
  std::ofstream(scratch.file("list.csv")) << "photo,mask,class,camera\n"
                                             "\"car,comma.png\",\"car,comma_mask.png\",,\n"
                                             "\"quoted.png\",,3,cam.json\n"
                                             "/abs/solo.png\n";
  const std::vector<BatchRow> rows = read_batch_list(scratch.file("list.csv"), "out");
  REQUIRE(rows.size() == 3);
  CHECK(rows[0].error.empty());
  CHECK(rows[0].photo == scratch.file("car,comma.png"));
  CHECK(rows[0].mask == scratch.file("car,comma_mask.png"));
  CHECK_FALSE(rows[0].class_index);
  CHECK_FALSE(rows[0].camera);
  CHECK(rows[0].output == fs::path("out") / "car,comma");
  CHECK(rows[1].photo == scratch.file("quoted.png"));
  CHECK(rows[1].class_index == 3);
  CHECK(rows[1].camera == scratch.file("cam.json"));
  CHECK(rows[2].error.empty());
  CHECK(rows[2].photo == "/abs/solo.png");
  CHECK(rows[2].row == 3);
}

TEST_CASE("read_batch_list: photos with one stem get distinct, stable item folders") {
  test::ScratchFolder scratch;
  std::ofstream(scratch.file("list.csv")) << "photo,mask,class,camera\n"
                                             "a/car.png,,,\n"
                                             "b/car.png,,,\n"
                                             "car-2.png,,,\n"
                                             "c/car.jpg,,,\n";
  std::vector<std::string> names;
  for (const BatchRow& row : read_batch_list(scratch.file("list.csv"), "out")) {
    names.push_back(row.output.filename().string());
  }
  // Row 2's `car-2` would be row 3's folder: it takes `car-2-2`.
  CHECK(names == std::vector<std::string>{"car", "car-2-2", "car-2", "car-4"});
}

TEST_CASE("read_batch_list: a bad row fails alone, with its row number and reason") {
  test::ScratchFolder scratch;
  std::ofstream(scratch.file("list.csv")) << "photo,mask,class,camera\n"
                                             "good.png,,1,\n"
                                             "car,comma.png,car,comma_mask.png,,\n"
                                             "bad_class.png,,two,\n"
                                             ",mask.png,,\n"
                                             "last.png,,,\n";
  const std::vector<BatchRow> rows = read_batch_list(scratch.file("list.csv"), "out");
  REQUIRE(rows.size() == 5);
  CHECK(rows[0].error.empty());
  CHECK(rows[1].row == 2);
  CHECK(rows[1].error.find("6 fields") != std::string::npos);
  CHECK(rows[2].error == "class 'two' is not an integer");
  CHECK(rows[3].error == "the row has no photo");
  CHECK(rows[4].error.empty());
  CHECK(rows[4].output == fs::path("out") / "last");
}

TEST_CASE("read_batch_list: a list that is not CSV fails as a whole, naming it") {
  test::ScratchFolder scratch;
  CHECK_THROWS_WITH_AS(read_batch_list(scratch.file("missing.csv"), "out"),
                       doctest::Contains("missing.csv"), Error);
  std::ofstream(scratch.file("open.csv")) << "photo,mask,class,camera\n\"never closed.png,,,\n";
  CHECK_THROWS_WITH_AS(read_batch_list(scratch.file("open.csv"), "out"),
                       doctest::Contains("unterminated quote"), Error);
}

}  // namespace meshinv::reconstruction
