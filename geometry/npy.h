#pragma once
// NumPy .npy arrays (format 1.0/2.0, little-endian, C order): latent codes, mesh maps and test
// references are exchanged with Python in this format.
#include <cstdint>
#include <string>
#include <vector>

#include "geometry/atomic_output.h"

namespace meshinv {

template <class T>
struct NpyArray {
  std::vector<size_t> shape;
  std::vector<T> values;  // C order
};

// Throws meshinv::Error naming `path` if the file is missing, truncated (its header's shape is
// checked against the file's size before anything is allocated), not .npy, Fortran-ordered,
// big-endian, or of another dtype than float32 ('<f4') / int64 ('<i8').
NpyArray<float> read_npy_float32(const std::string& path);
NpyArray<int64_t> read_npy_int64(const std::string& path);

// Writes a float32 array atomically; a failed write (a full disk) is a meshinv::Error.
void write_npy(const std::string& path, const NpyArray<float>& array);
// The same, staged in `output`: the file appears when `output` commits, with the others there.
void write_npy(StagedOutput& output, const std::string& path, const NpyArray<float>& array);

}  // namespace meshinv
