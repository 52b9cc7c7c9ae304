#include "core/train/pseudogt_dataset.h"

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "geometry/error.h"
#include "geometry/image_io.h"
#include "geometry/npy.h"
#include "tests/support/tiny_pseudogt.h"
#include "tests/test_support.h"

using namespace meshinv;
using namespace meshinv::train;

namespace {

void expect_error(const std::function<void()>& action, const std::string& fragment) {
  try {
    action();
    FAIL("no error; expected one containing \"" << fragment << "\"");
  } catch (const Error& error) {
    INFO(error.what());
    CHECK(std::string(error.what()).find(fragment) != std::string::npos);
  }
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

void write_text(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

}  // namespace

TEST_CASE("the pseudo-GT reader loads the tiny set: visible texels hold the photo colour") {
  test::ScratchFolder folder;
  test::write_tiny_pseudogt(folder.file("pgt"), {});
  const PseudoGtDataset set(folder.file("pgt"));
  CHECK(set.size() == 4);  // the skipped row is left out
  CHECK(set.texture_resolution() == 64);
  CHECK(set.class_count() == 1);
  const PseudoGtSample s = set.load(1, 32);
  CHECK(s.id == "item1");
  CHECK(s.photo.height == 32);
  const double visible = s.alpha.values.mean();
  CHECK(visible > 0.1);  // about half the surface faces the camera
  CHECK(visible < 0.8);
  for (Eigen::Index i = 0; i < s.alpha.values.size(); ++i) {
    if (s.alpha.values[i] == 0) REQUIRE(s.texture.values[i] == 0.0f);
  }
  CHECK(s.mesh_map.values.cwiseAbs().maxCoeff() > 0);
  CHECK(s.photo.values.cwiseAbs().maxCoeff() > 0);
}

TEST_CASE("bad pseudo-GT files are rejected with messages naming the file") {
  test::ScratchFolder folder;
  const std::string pgt = folder.file("pgt");
  test::write_tiny_pseudogt(pgt, {});
  const std::string manifest = pgt + "/manifest.csv";
  const std::string original = read_text(manifest);

  write_text(manifest, "id,texture\nx,y\n");
  expect_error([&] { PseudoGtDataset{pgt}; }, "manifest.csv: header must be");
  std::string text = original;
  text.replace(text.find("item2_mask.png"), 14, "gone.png");
  write_text(manifest, text);
  expect_error([&] { PseudoGtDataset{pgt}; },
               "mask file " + pgt + "/items/gone.png does not exist");
  text = original;
  text.replace(text.find(",ok,"), 4, ",maybe,");
  write_text(manifest, text);
  expect_error([&] { PseudoGtDataset{pgt}; }, "status must be ok or skipped");
  write_text(manifest, original);

  // Content problems surface when an item is read, naming its file.
  const PseudoGtDataset set(pgt);
  write_npy(pgt + "/items/item0_mesh_map.npy", {{3, 16, 16}, std::vector<float>(768, 0.0f)});
  expect_error([&] { set.load(0, 32); },
               "item0_mesh_map.npy: mesh map must have shape (3, 32, 32)");
  Image rgba = read_image(pgt + "/items/item1_texture.png");
  rgba.at(3, 3, 3) = 0.5f;
  write_image(pgt + "/items/item1_texture.png", rgba);
  expect_error([&] { set.load(1, 32); }, "item1_texture.png: alpha must be 0 (not visible) or 255");
  write_image(pgt + "/items/item2_texture.png", Image(32, 32, 4));
  expect_error([&] { set.load(2, 32); }, "item2_texture.png: texture must be RGBA 64x64");
  write_image(pgt + "/items/item3_photo.png", Image(64, 48, 3));
  expect_error([&] { set.load(3, 32); }, "item3_photo.png: photo must be square");
}

TEST_CASE("batches are per-epoch permutations fixed by the seed and the batch number") {
  const int items = 7, batch = 3;
  std::vector<int> stream;
  for (int64_t k = 0; k < 7; ++k) {
    const std::vector<int> b = batch_indices(items, batch, 11, k);
    CHECK(b == batch_indices(items, batch, 11, k));
    stream.insert(stream.end(), b.begin(), b.end());
  }
  for (int epoch = 0; epoch < 3; ++epoch) {
    const std::set<int> seen(stream.begin() + epoch * items, stream.begin() + (epoch + 1) * items);
    CHECK(seen.size() == size_t(items));  // every item once per epoch
  }
  std::vector<int> other;
  for (int64_t k = 0; k < 7; ++k) {
    const std::vector<int> b = batch_indices(items, batch, 12, k);
    other.insert(other.end(), b.begin(), b.end());
  }
  CHECK(other != stream);  // another seed, another order
  CHECK(batch_epoch(items, batch, 2) == 0);
  CHECK(batch_epoch(items, batch, 3) == 1);
}
