// The one parser of every --split option and the membership rule of manifest rows.
#include "core/dataset/split.h"

#include <doctest/doctest.h>

#include <string>

#include "geometry/error.h"

using namespace meshinv;
using namespace meshinv::dataset;

TEST_CASE("split: the three words parse and print back") {
  for (const Split split : {Split::train, Split::val, Split::all}) {
    CHECK(parse_split(split_name(split)) == split);
  }
  CHECK(std::string(split_name(Split::val)) == "val");
}

TEST_CASE("split: any other word is an error naming the option and the word") {
  for (const std::string bad : {"", "Train", "test", "train,val"}) {
    try {
      parse_split(bad);
      FAIL("accepted '" << bad << "'");
    } catch (const Error& error) {
      const std::string message = error.what();
      CHECK(message.find("--split") != std::string::npos);
      CHECK(message.find("'" + bad + "'") != std::string::npos);
    }
  }
}

TEST_CASE("split: rows belong to their own split or to all") {
  CHECK(in_split(Split::train, "train"));
  CHECK_FALSE(in_split(Split::train, "val"));
  CHECK(in_split(Split::val, "val"));
  CHECK_FALSE(in_split(Split::val, "train"));
  CHECK(in_split(Split::all, "train"));
  CHECK(in_split(Split::all, "val"));
}
