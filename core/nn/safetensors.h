#pragma once
// Model files in the safetensors format (readable by numpy without extra packages): 8-byte
// little-endian header length N, N bytes of JSON {name: {"dtype", "shape", "data_offsets":
// [begin, end]}, "__metadata__": {string: string}}, then the raw little-endian data; offsets are
// relative to the data section, which the tensors cover exactly (no overlap, no hole).
//
// The reader validates the whole file up front and then hands out float32 tensors by name with
// the shape the caller expects; every problem is a meshinv::Error naming the file and, where
// there is one, the tensor.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/nn/tensor.h"

namespace meshinv::nn {

// The header of a sane model is kilobytes; this bounds what a corrupt length makes us allocate.
inline constexpr uint64_t kMaxSafetensorsHeaderBytes = uint64_t(100) << 20;

class SafetensorsReader {
 public:
  // Reads and validates `path`: length, JSON, each entry's dtype / shape / offsets.
  explicit SafetensorsReader(const std::string& path);
  // The same for a file's bytes already in memory; `label` names it in messages.
  static SafetensorsReader from_bytes(std::string bytes, const std::string& label);

  const std::map<std::string, std::string>& metadata() const { return metadata_; }
  // The metadata value for `key`; throws naming the file and the key if absent.
  const std::string& metadata_value(const std::string& key) const;
  // The metadata value parsed as an integer in [minimum, maximum].
  int metadata_int(const std::string& key, int minimum, int maximum) const;

  bool contains(const std::string& name) const { return entries_.count(name) > 0; }
  std::vector<std::string> names() const;
  // The file's shape of tensor `name` (throws if absent).
  const std::vector<int64_t>& shape(const std::string& name) const;

  // Copies float32 tensor `name` into `out` (resized to `out_shape`, whose element count must
  // match) after checking that it exists, has dtype F32 and exactly the shape `file_shape`, and
  // holds only finite values. Marks it as read.
  void read(const std::string& name, const std::vector<int64_t>& file_shape, Tensor& out,
            const Shape& out_shape);
  // The same for a tensor stored as F32 or F16 (IS-Net's weights ship in half precision): half
  // values are widened to float32 exactly, infinities and NaNs refused as read() does.
  void read_widened(const std::string& name, const std::vector<int64_t>& file_shape, Tensor& out,
                    const Shape& out_shape);
  // Throws naming the first tensor that no read() asked for.
  void check_all_read() const;

  const std::string& label() const { return label_; }

 private:
  struct Entry {
    std::string dtype;
    std::vector<int64_t> shape;
    uint64_t begin = 0, end = 0;
    bool read = false;
  };
  SafetensorsReader() = default;
  void parse();
  // The entry `name` after checking that it exists, has one of `dtypes` and the shape
  // `file_shape`, and that its data fill `out_shape`.
  Entry& checked_entry(const std::string& name, const std::vector<std::string>& dtypes,
                       const std::vector<int64_t>& file_shape, const Shape& out_shape);
  void check_finite(const std::string& name, const Tensor& out) const;

  std::string label_;
  std::string bytes_;
  uint64_t data_start_ = 0;
  std::map<std::string, std::string> metadata_;
  std::map<std::string, Entry> entries_;
};

// One float32 tensor to write: its name, the shape recorded in the file, and its values.
struct SafetensorsTensor {
  std::string name;
  std::vector<int64_t> shape;
  const Tensor* values;
};

// Writes the tensors (in the given order) and metadata to `path` atomically. Throws
// meshinv::Error naming the tensor when a shape does not match its element count, a name repeats
// or is "__metadata__", or the file cannot be written.
void write_safetensors(const std::string& path, const std::map<std::string, std::string>& metadata,
                       const std::vector<SafetensorsTensor>& tensors);

// "(a, b, c)".
std::string shape_string(const std::vector<int64_t>& shape);

}  // namespace meshinv::nn
