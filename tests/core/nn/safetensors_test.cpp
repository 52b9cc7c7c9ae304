#include "core/nn/safetensors.h"

#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "geometry/error.h"
#include "tests/test_support.h"

using namespace meshinv;
using namespace meshinv::nn;

namespace {

// A file made of a header length, `header` and `data`, written as is (for corrupt files).
void write_raw(const std::string& path, const std::string& header, const std::string& data,
               uint64_t declared_length = UINT64_MAX) {
  const uint64_t length = declared_length == UINT64_MAX ? header.size() : declared_length;
  std::ofstream out(path, std::ios::binary);
  for (int i = 0; i < 8; ++i) out.put(char((length >> (8 * i)) & 0xff));
  out << header << data;
}

std::string floats(std::initializer_list<float> values) {
  std::string bytes(values.size() * 4, '\0');
  std::memcpy(bytes.data(), std::data(values), bytes.size());
  return bytes;
}

// Reading tensor "a" as 2 × 2 from `path` fails with a message holding `expected`.
void expect_error(const std::string& path, const std::string& expected) {
  INFO("expected: " << expected);
  try {
    SafetensorsReader reader(path);
    Tensor t;
    reader.read("a", {2, 2}, t, {2, 2, 1, 1});
    reader.check_all_read();
    FAIL("accepted");
  } catch (const Error& e) {
    const std::string message = e.what();
    INFO("message: " << message);
    CHECK(message.find(path) != std::string::npos);
    CHECK(message.find(expected) != std::string::npos);
  }
}

}  // namespace

TEST_CASE("safetensors round-trip keeps names shapes values and metadata") {
  const test::ScratchFolder folder;
  Tensor a(2, 3, 1, 1), b(4, 1, 1, 1);
  for (int i = 0; i < 6; ++i) a.data()[i] = float(i) - 2.5f;
  b.flat() << 1e-30f, -7, 3.25f, 0;
  write_safetensors(folder.file("m.safetensors"), {{"architecture", "test"}, {"width", "12"}},
                    {{"layer.weight", {2, 3}, &a}, {"layer.bias", {4}, &b}});
  SafetensorsReader reader(folder.file("m.safetensors"));
  CHECK(reader.metadata_value("architecture") == "test");
  CHECK(reader.metadata_int("width", 1, 100) == 12);
  CHECK_THROWS_WITH_AS(reader.metadata_int("width", 13, 100), doctest::Contains("\"width\""),
                       Error);
  CHECK_THROWS_WITH_AS(reader.metadata_value("depth"), doctest::Contains("no \"depth\""), Error);
  CHECK(reader.names() == std::vector<std::string>{"layer.bias", "layer.weight"});
  CHECK(reader.shape("layer.weight") == std::vector<int64_t>{2, 3});
  Tensor back;
  CHECK_THROWS_AS(reader.check_all_read(), Error);
  reader.read("layer.weight", {2, 3}, back, {2, 3, 1, 1});
  CHECK(back.flat() == a.flat());
  CHECK_THROWS_WITH_AS(reader.check_all_read(),
                       doctest::Contains("unexpected tensor \"layer.bias\""), Error);
  reader.read("layer.bias", {4}, back, {4, 1, 1, 1});
  CHECK(back.flat() == b.flat());
  reader.check_all_read();
  // Data is 8-byte aligned, as the reference writer does.
  std::ifstream in(folder.file("m.safetensors"), std::ios::binary);
  uint64_t length = 0;
  in.read(reinterpret_cast<char*>(&length), 8);
  CHECK(length % 8 == 0);
}

TEST_CASE("safetensors reader rejects corrupt files by file and tensor name") {
  const test::ScratchFolder folder;
  const std::string path = folder.file("bad.safetensors");
  const std::string good_header =
      R"({"a":{"dtype":"F32","shape":[2,2],"data_offsets":[0,16]},"__metadata__":{"k":"v"}})";
  const std::string data = floats({1, 2, 3, 4});
  write_raw(path, good_header, data);
  SafetensorsReader(path).metadata_value("k");  // the well-formed version loads

  // Truncated inside the data, inside the header, inside the length.
  std::filesystem::resize_file(path, 8 + good_header.size() + 10);
  expect_error(path, "outside the 10-byte data section");
  std::filesystem::resize_file(path, 30);
  expect_error(path, "truncated");
  std::filesystem::resize_file(path, 5);
  expect_error(path, "truncated: 5 bytes");
  std::filesystem::resize_file(path, 0);
  expect_error(path, "truncated: 0 bytes");

  write_raw(path, good_header, data, uint64_t(1) << 62);
  expect_error(path, "header length");
  write_raw(path, "PK\x03\x04 not json at all", data);
  expect_error(path, "not a JSON object");
  write_raw(path, R"({"a":{"dtype":"F32",)", data);
  expect_error(path, "not valid JSON");
  write_raw(path, R"({"a":{"dtype":"F16","shape":[2,4],"data_offsets":[0,16]}})", data);
  expect_error(path, "tensor \"a\": dtype F16, expected F32");
  write_raw(path, R"({"a":{"dtype":"Q7","shape":[2,2],"data_offsets":[0,16]}})", data);
  expect_error(path, "unknown dtype");
  write_raw(path, R"({"a":{"dtype":"F32","shape":[4],"data_offsets":[0,16]}})", data);
  expect_error(path, "tensor \"a\": shape (4), expected (2, 2)");
  write_raw(path, R"({"a":{"dtype":"F32","shape":[2,-2],"data_offsets":[0,16]}})", data);
  expect_error(path, "not a non-negative integer");
  write_raw(path, R"({"a":{"dtype":"F32","shape":[2,3],"data_offsets":[0,16]}})", data);
  expect_error(path, "does not match its 16 data bytes");
  write_raw(path, R"({"a":{"dtype":"F32","shape":[2,2],"data_offsets":[8,24]}})", data);
  expect_error(path, "outside the 16-byte data section");
  write_raw(path, R"({"a":{"dtype":"F32","shape":[2,2],"data_offsets":[16,0]}})", data);
  expect_error(path, "data_offsets [16, 0]");
  write_raw(path,
            R"({"a":{"dtype":"F32","shape":[2,2],"data_offsets":[0,16]},)"
            R"("b":{"dtype":"F32","shape":[2],"data_offsets":[8,16]}})",
            data);
  expect_error(path, "overlap");
  write_raw(path, R"({"a":{"dtype":"F32","shape":[2,2],"data_offsets":[0,16]}})", data + "xxxx");
  expect_error(path, "4 bytes after the last tensor");
  write_raw(path, R"({"b":{"dtype":"F32","shape":[2,2],"data_offsets":[0,16]}})", data);
  expect_error(path, "tensor \"a\" is missing");
  write_raw(path,
            R"({"a":{"dtype":"F32","shape":[2,2],"data_offsets":[0,16]},)"
            R"("extra":{"dtype":"F32","shape":[1],"data_offsets":[16,20]}})",
            data + floats({5}));
  expect_error(path, "unexpected tensor \"extra\"");
  write_raw(path,
            R"({"a":{"dtype":"F32","shape":[2,2],"data_offsets":[0,16]},"__metadata__":{"k":3}})",
            data);
  expect_error(path, "not a string");
  write_raw(path, R"({"a":{"dtype":"F32","shape":[2,2]}})", data);
  expect_error(path, "exactly dtype, shape and data_offsets");
  write_raw(path, good_header, floats({1, std::numeric_limits<float>::quiet_NaN(), 3, 4}));
  expect_error(path, "tensor \"a\": holds a non-finite value");
  write_raw(path, good_header, floats({1, 2, -std::numeric_limits<float>::infinity(), 4}));
  expect_error(path, "non-finite value (-inf) at element 2");
  expect_error(folder.file("absent.safetensors"), "no such model file");
}

TEST_CASE("safetensors writer refuses inconsistent tensors and leaves no file") {
  const test::ScratchFolder folder;
  Tensor a(2, 3);
  CHECK_THROWS_WITH_AS(write_safetensors(folder.file("m.safetensors"), {}, {{"a", {7}, &a}}),
                       doctest::Contains("tensor \"a\": shape (7)"), Error);
  CHECK_THROWS_AS(
      write_safetensors(folder.file("m.safetensors"), {}, {{"a", {6}, &a}, {"a", {6}, &a}}), Error);
  CHECK(folder.entries().empty());
}

TEST_CASE("half-precision tensors are widened exactly, and their non-finite values refused") {
  const test::ScratchFolder folder;
  const std::string path = folder.file("half.safetensors");
  // 1, −2, 65504 (the largest half), 2⁻²⁴ (the smallest subnormal), 0.333251953125 (0x3555), −0.
  const uint16_t halves[] = {0x3c00, 0xc000, 0x7bff, 0x0001, 0x3555, 0x8000};
  std::string data(sizeof halves, '\0');
  std::memcpy(data.data(), halves, data.size());
  write_raw(path, R"({"w":{"dtype":"F16","shape":[2,3],"data_offsets":[0,12]}})", data);
  SafetensorsReader reader(path);
  Tensor t;
  reader.read_widened("w", {2, 3}, t, {2, 3, 1, 1});
  const float expected[] = {1.0f, -2.0f, 65504.0f, 5.9604644775390625e-8f, 0.333251953125f, -0.0f};
  for (int i = 0; i < 6; ++i) CHECK(t.data()[i] == expected[i]);
  CHECK(std::signbit(t.data()[5]));
  reader.check_all_read();
  // read() itself keeps insisting on float32.
  CHECK_THROWS_WITH_AS(reader.read("w", {2, 3}, t, {2, 3, 1, 1}),
                       doctest::Contains("dtype F16, expected F32"), Error);

  const uint16_t infinite[] = {0x3c00, 0x7c00};
  data.assign(sizeof infinite, '\0');
  std::memcpy(data.data(), infinite, data.size());
  write_raw(path, R"({"w":{"dtype":"F16","shape":[2],"data_offsets":[0,4]}})", data);
  SafetensorsReader bad(path);
  CHECK_THROWS_WITH_AS(bad.read_widened("w", {2}, t, {2, 1, 1, 1}),
                       doctest::Contains("non-finite value (inf) at element 1"), Error);
  write_raw(path, R"({"w":{"dtype":"I16","shape":[2],"data_offsets":[0,4]}})", data);
  SafetensorsReader integer(path);
  CHECK_THROWS_WITH_AS(integer.read_widened("w", {2}, t, {2, 1, 1, 1}),
                       doctest::Contains("dtype I16, expected F32 or F16"), Error);
}
