#include "core/train/sample_grid_file.h"

#include <doctest/doctest.h>

#include <filesystem>
#include <iterator>

#include "geometry/image_io.h"
#include "geometry/template_sphere.h"
#include "tests/test_support.h"

using namespace meshinv;
using namespace meshinv::train;

TEST_CASE(
    "the sample grid file is grid.png in a fresh output folder, the picture sample_grid makes") {
  prior::GeneratorConfig config;
  config.latent_dim = 4;
  config.class_count = 0;
  config.mesh_resolution = 8;
  config.texture_resolution = 64;
  config.widths = {8, 8, 8, 4, 4, 4, 4, 4, 8};
  prior::Generator generator(config);
  generator.initialize_weights(3);
  SampleGridOptions options;
  options.samples = 2;
  options.views = 2;
  options.view_size = 32;
  test::ScratchFolder folder;
  const std::string output = folder.file("grid_out");
  const std::string path = write_sample_grid_file(output, generator, 16, options);
  CHECK(path == (std::filesystem::path(output) / "grid.png").string());
  const Image written = read_image(path);
  const Image expected = sample_grid(generator, make_template_sphere(16), options);
  CHECK(written.width == expected.width);
  CHECK(written.height == expected.height);
  const auto entries = std::filesystem::directory_iterator(output);
  CHECK(std::distance(begin(entries), end(entries)) == 1);
}
