#include "core/prior/model_axes.h"

#include <doctest/doctest.h>

#include <filesystem>

#include "core/nn/safetensors.h"
#include "core/nn/state_dict.h"
#include "core/prior/generator.h"
#include "core/prior/generator_file.h"
#include "geometry/error.h"
#include "tests/core/prior/small_generator_config.h"
#include "tests/test_support.h"

using namespace meshinv;
using namespace meshinv::prior;

namespace {

const std::filesystem::path kBundledModel = std::filesystem::path(MESHINV_TEST_DATA_DIR) / ".." /
                                            ".." / "samples" / "models" / "cars_small.safetensors";

}  // namespace

TEST_CASE("the model's up and front axes are written to its file, read back and defaulted") {
  const test::ScratchFolder folder;
  GeneratorConfig config = test::small_generator_config(0);
  config.axes.up = -Eigen::Vector3f::UnitY();
  config.axes.front = Eigen::Vector3f::UnitX();
  Generator generator(config);
  generator.initialize_weights(3);
  const std::string path = folder.file("axes.safetensors");
  save_generator(path, generator);
  const nn::SafetensorsReader reader(path);
  CHECK(reader.metadata_value("up_axis") == "-y");
  CHECK(reader.metadata_value("front_axis") == "+x");
  const auto loaded = load_generator(path);
  CHECK(loaded->config().axes.up == -Eigen::Vector3f::UnitY());
  CHECK(loaded->config().axes.front == Eigen::Vector3f::UnitX());

  // A file without the entries (an older model, or a checkpoint converted before them): the
  // project's canonical frame, up +z and front +y.
  std::map<std::string, std::string> metadata = config.to_metadata();
  metadata.erase("up_axis");
  metadata.erase("front_axis");
  nn::write_state(folder.file("old.safetensors"), metadata, generator.state());
  const auto old = load_generator(folder.file("old.safetensors"));
  CHECK(old->config().axes.up == Eigen::Vector3f::UnitZ());
  CHECK(old->config().axes.front == Eigen::Vector3f::UnitY());

  const auto expect_error = [&](const std::map<std::string, std::string>& bad,
                                const std::string& expected) {
    const std::string file = folder.file("bad.safetensors");
    nn::write_state(file, bad, generator.state());
    CHECK_THROWS_WITH_AS(load_generator(file), doctest::Contains(expected.c_str()), Error);
    CHECK_THROWS_WITH_AS(load_generator(file), doctest::Contains(file.c_str()), Error);
  };
  metadata = config.to_metadata();
  metadata["up_axis"] = "z";
  expect_error(metadata, "\"up_axis\" = \"z\" is not one of +x, -x, +y, -y, +z, -z");
  metadata["up_axis"] = "+w";
  expect_error(metadata, "\"up_axis\" = \"+w\" is not one of");
  metadata["up_axis"] = "-x";
  expect_error(metadata, "\"up_axis\" (-x) and \"front_axis\" (+x) must be perpendicular");
}

TEST_CASE("the bundled car prior records up +z, front +y") {
  const nn::SafetensorsReader reader(kBundledModel.string());
  CHECK(reader.metadata_value("up_axis") == "+z");
  CHECK(reader.metadata_value("front_axis") == "+y");
}

TEST_CASE("axis names are the signed largest component") {
  CHECK(axis_name(Eigen::Vector3f(0, 0, 1)) == "+z");
  CHECK(axis_name(Eigen::Vector3f(0, -1, 0)) == "-y");
  CHECK(axis_name(Eigen::Vector3f(1, 0, 0)) == "+x");
}
