#include "geometry/npy.h"

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include "geometry/error.h"
#include "tests/test_support.h"

using namespace meshinv;

TEST_CASE("npy files written by NumPy are read with their shape and values") {
  const NpyArray<float> z = read_npy_float32(test::data_path("oracle/z.npy"));
  CHECK(z.shape == std::vector<size_t>{3, 64});
  CHECK(z.values.size() == 192);
  const NpyArray<int64_t> classes = read_npy_int64(test::data_path("oracle/classes.npy"));
  CHECK(classes.values == std::vector<int64_t>{0, 17, 199});
}

TEST_CASE("npy arrays round-trip and bad files are rejected by name") {
  const test::ScratchFolder folder;
  NpyArray<float> array{{2, 3, 4}, {}};
  for (int i = 0; i < 24; ++i) array.values.push_back(float(i) * 0.5f);
  write_npy(folder.file("a.npy"), array);
  const NpyArray<float> back = read_npy_float32(folder.file("a.npy"));
  CHECK(back.shape == array.shape);
  CHECK(back.values == array.values);

  CHECK_THROWS_AS(read_npy_int64(folder.file("a.npy")), Error);  // wrong dtype
  const auto size = std::filesystem::file_size(folder.file("a.npy"));
  std::filesystem::resize_file(folder.file("a.npy"), size - 8);
  try {
    read_npy_float32(folder.file("a.npy"));
    FAIL("truncated file was accepted");
  } catch (const Error& e) {
    CHECK(std::string(e.what()).find("truncated") != std::string::npos);
  }
}
