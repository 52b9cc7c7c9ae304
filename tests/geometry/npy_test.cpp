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

TEST_CASE("a .npy header claiming more elements than the file holds is refused before allocating") {
  const test::ScratchFolder folder;
  // GZ_z_shape_lie: a 64-value latent code whose header claims 10^12 (and 2^64 x 2) elements.
  for (const std::string shape : {"(1000000, 1000000)", "(18446744073709551615, 2)"}) {
    std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': " + shape + ", }";
    header.append(64 - (10 + header.size() + 1) % 64, ' ');
    header.push_back('\n');
    std::ofstream out(folder.file("z.npy"), std::ios::binary);
    out.write("\x93NUMPY\x01\x00", 8);
    out.put(char(header.size() & 0xff));
    out.put(char(header.size() >> 8));
    out << header << std::string(64 * 4, '\0');
    out.close();
    INFO(shape);
    CHECK_THROWS_WITH_AS(read_npy_float32(folder.file("z.npy")),
                         doctest::Contains("z.npy: truncated: the header's shape"), Error);
  }
}
