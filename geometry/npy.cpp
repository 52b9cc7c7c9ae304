#include "geometry/npy.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <numeric>
#include <regex>

#include "geometry/atomic_output.h"
#include "geometry/error.h"

namespace meshinv {
namespace {

constexpr char kMagic[] = "\x93NUMPY";

template <class T>
NpyArray<T> read_npy(const std::string& path, const std::string& dtype) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw file_error(path, "cannot open");
  char magic[6];
  unsigned char version[2];
  in.read(magic, 6);
  in.read(reinterpret_cast<char*>(version), 2);
  if (!in || std::memcmp(magic, kMagic, 6) != 0) throw file_error(path, "not a .npy file");
  uint32_t header_length = 0;
  if (version[0] == 1) {
    unsigned char b[2];
    in.read(reinterpret_cast<char*>(b), 2);
    header_length = uint32_t(b[0]) | uint32_t(b[1]) << 8;
  } else {
    unsigned char b[4];
    in.read(reinterpret_cast<char*>(b), 4);
    header_length =
        uint32_t(b[0]) | uint32_t(b[1]) << 8 | uint32_t(b[2]) << 16 | uint32_t(b[3]) << 24;
  }
  std::string header(header_length, '\0');
  in.read(header.data(), std::streamsize(header_length));
  if (!in) throw file_error(path, "truncated .npy header");

  std::smatch match;
  if (!std::regex_search(header, match, std::regex("'descr':\\s*'([^']*)'")) || match[1] != dtype) {
    throw file_error(path, "expected dtype " + dtype + ", found header " + header);
  }
  if (std::regex_search(header, std::regex("'fortran_order':\\s*True"))) {
    throw file_error(path, "Fortran-ordered arrays are not supported");
  }
  if (!std::regex_search(header, match, std::regex("'shape':\\s*\\(([^)]*)\\)"))) {
    throw file_error(path, "no shape in .npy header");
  }
  NpyArray<T> array;
  const std::string dims = match[1];
  const std::regex number("[0-9]+");
  // The header's shape is checked against the bytes the file holds before anything is allocated.
  const std::streamoff data_start = in.tellg();
  in.seekg(0, std::ios::end);
  const uint64_t data_bytes = uint64_t(in.tellg() - data_start);
  in.seekg(data_start);
  const uint64_t max_count = data_bytes / sizeof(T);
  uint64_t count = 1;
  for (auto it = std::sregex_iterator(dims.begin(), dims.end(), number);
       it != std::sregex_iterator(); ++it) {
    const std::string digits = it->str();
    const uint64_t dim = digits.size() > 18 ? UINT64_MAX : std::stoull(digits);
    if (dim != 0 && count > max_count / dim) {
      throw file_error(path, "truncated: the header's shape (" + dims +
                                 ") needs more than the file's " + std::to_string(data_bytes) +
                                 " bytes of data");
    }
    count *= dim;
    array.shape.push_back(size_t(dim));
  }
  array.values.resize(size_t(count));
  in.read(reinterpret_cast<char*>(array.values.data()), std::streamsize(count * sizeof(T)));
  if (!in) throw file_error(path, "truncated .npy data");
  return array;
}

}  // namespace

NpyArray<float> read_npy_float32(const std::string& path) { return read_npy<float>(path, "<f4"); }
NpyArray<int64_t> read_npy_int64(const std::string& path) { return read_npy<int64_t>(path, "<i8"); }

void write_npy(StagedOutput& output, const std::string& path, const NpyArray<float>& array) {
  const size_t count =
      std::accumulate(array.shape.begin(), array.shape.end(), size_t(1), std::multiplies<>());
  if (count != array.values.size()) throw file_error(path, "array shape does not match its data");
  std::string shape;
  for (const size_t d : array.shape) shape += std::to_string(d) + ",";
  if (array.shape.size() > 1) shape.pop_back();
  std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': (" + shape + "), }";
  // Magic (6) + version (2) + length (2) + header + '\n' is padded to a multiple of 64.
  const size_t total = 10 + header.size() + 1;
  header.append((64 - total % 64) % 64, ' ');
  header.push_back('\n');

  const std::string temporary = output.stage(path);
  {
    std::ofstream out(temporary, std::ios::binary);
    const unsigned char version[2] = {1, 0};
    const unsigned char length[2] = {static_cast<unsigned char>(header.size() & 0xff),
                                     static_cast<unsigned char>(header.size() >> 8)};
    out.write(kMagic, 6);
    out.write(reinterpret_cast<const char*>(version), 2);
    out.write(reinterpret_cast<const char*>(length), 2);
    out << header;
    out.write(reinterpret_cast<const char*>(array.values.data()),
              std::streamsize(count * sizeof(float)));
    out.close();  // the last flush is where a full disk shows
    if (!out) throw file_error(path, std::string("cannot write (") + std::strerror(errno) + ")");
  }
}

void write_npy(const std::string& path, const NpyArray<float>& array) {
  StagedOutput output;
  write_npy(output, path, array);
  output.commit();
}

}  // namespace meshinv
