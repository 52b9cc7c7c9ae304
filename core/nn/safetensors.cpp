#include "core/nn/safetensors.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>

#include "geometry/atomic_output.h"
#include "geometry/error.h"

namespace meshinv::nn {
namespace {

constexpr char kMetadataKey[] = "__metadata__";

// Bytes per element of the dtypes the format defines.
int dtype_size(const std::string& dtype) {
  static const std::map<std::string, int> sizes = {
      {"F64", 8}, {"F32", 4}, {"F16", 2}, {"BF16", 2}, {"I64", 8}, {"I32", 4}, {"I16", 2},
      {"I8", 1},  {"U64", 8}, {"U32", 4}, {"U16", 2},  {"U8", 1},  {"BOOL", 1}};
  const auto it = sizes.find(dtype);
  return it == sizes.end() ? 0 : it->second;
}

// IEEE 754 binary16 → binary32, exact (every half is a float): sign, then normal numbers rebias
// the exponent, subnormals are m·2⁻²⁴, all-ones exponents are infinities and NaNs.
float half_to_float(uint16_t bits) {
  const float sign = (bits & 0x8000u) ? -1.0f : 1.0f;
  const int exponent = (bits >> 10) & 0x1f;
  const int mantissa = bits & 0x3ff;
  if (exponent == 0) return sign * std::ldexp(float(mantissa), -24);
  if (exponent == 31) {
    return mantissa == 0 ? sign * std::numeric_limits<float>::infinity()
                         : std::numeric_limits<float>::quiet_NaN();
  }
  return sign * std::ldexp(float(mantissa | 0x400), exponent - 25);
}

uint64_t little_endian_u64(const char* bytes) {
  uint64_t value = 0;
  for (int i = 7; i >= 0; --i) value = value << 8 | uint64_t(static_cast<unsigned char>(bytes[i]));
  return value;
}

// The JSON header of a safetensors file's `bytes`; sets `data_start` to the offset of the data
// section. Errors name `label`.
nlohmann::json read_header(const std::string& bytes, const std::string& label,
                           uint64_t& data_start) {
  if (bytes.size() < 8) {
    throw file_error(label, "truncated: " + std::to_string(bytes.size()) +
                                " bytes, not even the 8-byte safetensors header length");
  }
  const uint64_t header_length = little_endian_u64(bytes.data());
  if (header_length < 2 || header_length > kMaxSafetensorsHeaderBytes ||
      header_length > bytes.size() - 8) {
    throw file_error(label, "not a safetensors file or truncated: header length " +
                                std::to_string(header_length) + " with " +
                                std::to_string(bytes.size()) + " bytes in the file");
  }
  if (bytes[8] != '{')
    throw file_error(label, "not a safetensors file: header is not a JSON object");
  data_start = 8 + header_length;
  nlohmann::json header;
  try {
    header = nlohmann::json::parse(bytes.begin() + 8, bytes.begin() + std::ptrdiff_t(data_start));
  } catch (const nlohmann::json::exception& e) {
    throw file_error(label, std::string("safetensors header is not valid JSON (") + e.what() + ")");
  }
  if (!header.is_object()) throw file_error(label, "safetensors header is not a JSON object");
  return header;
}

}  // namespace

std::string shape_string(const std::vector<int64_t>& shape) {
  std::string text = "(";
  for (size_t i = 0; i < shape.size(); ++i) text += (i ? ", " : "") + std::to_string(shape[i]);
  return text + ")";
}

SafetensorsReader::SafetensorsReader(const std::string& path) : label_(path) {
  if (!std::filesystem::is_regular_file(path)) throw file_error(path, "no such model file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw file_error(path, "cannot open");
  bytes_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  if (in.bad()) throw file_error(path, "cannot read");
  parse();
}

SafetensorsReader SafetensorsReader::from_bytes(std::string bytes, const std::string& label) {
  SafetensorsReader reader;
  reader.label_ = label;
  reader.bytes_ = std::move(bytes);
  reader.parse();
  return reader;
}

void SafetensorsReader::parse() {
  const nlohmann::json header = read_header(bytes_, label_, data_start_);
  const uint64_t data_size = bytes_.size() - data_start_;

  std::vector<std::pair<uint64_t, uint64_t>> ranges;
  for (const auto& [name, value] : header.items()) {
    if (name == kMetadataKey) {
      if (!value.is_object()) throw file_error(label_, "__metadata__ is not a JSON object");
      for (const auto& [key, text] : value.items()) {
        if (!text.is_string()) {
          throw file_error(label_, "__metadata__ value of \"" + key + "\" is not a string");
        }
        metadata_[key] = text.get<std::string>();
      }
      continue;
    }
    const std::string where = "tensor \"" + name + "\": ";
    if (!value.is_object() || value.size() != 3 || !value.contains("dtype") ||
        !value.contains("shape") || !value.contains("data_offsets")) {
      throw file_error(label_, where + "entry must hold exactly dtype, shape and data_offsets");
    }
    Entry entry;
    if (!value["dtype"].is_string() || dtype_size(value["dtype"].get<std::string>()) == 0) {
      throw file_error(label_, where + "unknown dtype " + value["dtype"].dump());
    }
    entry.dtype = value["dtype"].get<std::string>();
    const nlohmann::json& shape = value["shape"];
    if (!shape.is_array()) throw file_error(label_, where + "shape is not an array");
    uint64_t count = 1;
    for (const nlohmann::json& d : shape) {
      if (!d.is_number_unsigned()) {
        throw file_error(label_,
                         where + "shape entry " + d.dump() + " is not a non-negative integer");
      }
      const uint64_t extent = d.get<uint64_t>();
      if (extent > uint64_t(INT32_MAX) || __builtin_mul_overflow(count, extent, &count)) {
        throw file_error(label_, where + "shape " + shape.dump() + " is too large");
      }
      entry.shape.push_back(int64_t(extent));
    }
    const nlohmann::json& offsets = value["data_offsets"];
    if (!offsets.is_array() || offsets.size() != 2 || !offsets[0].is_number_unsigned() ||
        !offsets[1].is_number_unsigned()) {
      throw file_error(label_, where + "data_offsets must be two non-negative integers");
    }
    entry.begin = offsets[0].get<uint64_t>();
    entry.end = offsets[1].get<uint64_t>();
    if (entry.begin > entry.end || entry.end > data_size) {
      throw file_error(label_, where + "data_offsets [" + std::to_string(entry.begin) + ", " +
                                   std::to_string(entry.end) + "] outside the " +
                                   std::to_string(data_size) + "-byte data section (truncated?)");
    }
    uint64_t bytes = 0;
    if (__builtin_mul_overflow(count, uint64_t(dtype_size(entry.dtype)), &bytes) ||
        bytes != entry.end - entry.begin) {
      throw file_error(label_, where + "shape " + shape_string(entry.shape) + " of " + entry.dtype +
                                   " does not match its " +
                                   std::to_string(entry.end - entry.begin) + " data bytes");
    }
    ranges.emplace_back(entry.begin, entry.end);
    entries_[name] = std::move(entry);
  }
  std::sort(ranges.begin(), ranges.end());
  uint64_t covered = 0;
  for (const auto& [begin, end] : ranges) {
    if (begin < covered) throw file_error(label_, "tensor data ranges overlap");
    if (begin > covered) throw file_error(label_, "tensor data has a hole");
    covered = end;
  }
  if (covered != data_size) {
    throw file_error(label_, std::to_string(data_size - covered) +
                                 " bytes after the last tensor: not a safetensors file");
  }
}

const std::string& SafetensorsReader::metadata_value(const std::string& key) const {
  const auto it = metadata_.find(key);
  if (it == metadata_.end()) throw file_error(label_, "metadata has no \"" + key + "\"");
  return it->second;
}

int SafetensorsReader::metadata_int(const std::string& key, int minimum, int maximum) const {
  const std::string& text = metadata_value(key);
  size_t used = 0;
  long long value = 0;
  try {
    value = std::stoll(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || value < minimum || value > maximum) {
    throw file_error(label_, "metadata \"" + key + "\" = \"" + text + "\" is not an integer in [" +
                                 std::to_string(minimum) + ", " + std::to_string(maximum) + "]");
  }
  return int(value);
}

std::vector<std::string> SafetensorsReader::names() const {
  std::vector<std::string> result;
  for (const auto& entry : entries_) result.push_back(entry.first);
  return result;
}

const std::vector<int64_t>& SafetensorsReader::shape(const std::string& name) const {
  const auto it = entries_.find(name);
  if (it == entries_.end()) throw file_error(label_, "tensor \"" + name + "\" is missing");
  return it->second.shape;
}

SafetensorsReader::Entry& SafetensorsReader::checked_entry(const std::string& name,
                                                           const std::vector<std::string>& dtypes,
                                                           const std::vector<int64_t>& file_shape,
                                                           const Shape& out_shape) {
  const auto it = entries_.find(name);
  if (it == entries_.end()) throw file_error(label_, "tensor \"" + name + "\" is missing");
  Entry& entry = it->second;
  const std::string where = "tensor \"" + name + "\": ";
  if (std::find(dtypes.begin(), dtypes.end(), entry.dtype) == dtypes.end()) {
    std::string expected;
    for (const std::string& dtype : dtypes) expected += (expected.empty() ? "" : " or ") + dtype;
    throw file_error(label_, where + "dtype " + entry.dtype + ", expected " + expected);
  }
  if (entry.shape != file_shape) {
    throw file_error(label_, where + "shape " + shape_string(entry.shape) + ", expected " +
                                 shape_string(file_shape));
  }
  if (uint64_t(out_shape.count()) * uint64_t(dtype_size(entry.dtype)) != entry.end - entry.begin) {
    throw file_error(label_, where + "does not fill " + out_shape.to_string());
  }
  return entry;
}

void SafetensorsReader::check_finite(const std::string& name, const Tensor& out) const {
  for (Eigen::Index i = 0; i < out.size(); ++i) {
    if (!std::isfinite(out.data()[i])) {
      throw file_error(label_, "tensor \"" + name + "\": holds a non-finite value (" +
                                   std::to_string(out.data()[i]) + ") at element " +
                                   std::to_string(i));
    }
  }
}

void SafetensorsReader::read(const std::string& name, const std::vector<int64_t>& file_shape,
                             Tensor& out, const Shape& out_shape) {
  Entry& entry = checked_entry(name, {"F32"}, file_shape, out_shape);
  out.resize(out_shape);
  std::memcpy(out.data(), bytes_.data() + data_start_ + entry.begin, entry.end - entry.begin);
  check_finite(name, out);
  entry.read = true;
}

void SafetensorsReader::read_widened(const std::string& name,
                                     const std::vector<int64_t>& file_shape, Tensor& out,
                                     const Shape& out_shape) {
  Entry& entry = checked_entry(name, {"F32", "F16"}, file_shape, out_shape);
  if (entry.dtype == "F32") {
    read(name, file_shape, out, out_shape);
    return;
  }
  out.resize(out_shape);
  const char* source = bytes_.data() + data_start_ + entry.begin;
  for (Eigen::Index i = 0; i < out.size(); ++i) {
    uint16_t bits = 0;
    std::memcpy(&bits, source + 2 * i, 2);
    out.data()[i] = half_to_float(bits);
  }
  check_finite(name, out);
  entry.read = true;
}

void SafetensorsReader::check_all_read() const {
  for (const auto& [name, entry] : entries_) {
    if (!entry.read) throw file_error(label_, "unexpected tensor \"" + name + "\"");
  }
}

void write_safetensors(const std::string& path, const std::map<std::string, std::string>& metadata,
                       const std::vector<SafetensorsTensor>& tensors) {
  nlohmann::ordered_json header = nlohmann::ordered_json::object();
  if (!metadata.empty()) header[kMetadataKey] = metadata;
  uint64_t offset = 0;
  std::set<std::string> seen;
  for (const SafetensorsTensor& t : tensors) {
    int64_t count = 1;
    for (const int64_t d : t.shape) count *= d;
    if (t.name == kMetadataKey || !seen.insert(t.name).second) {
      throw file_error(path, "tensor name \"" + t.name + "\" repeats or is reserved");
    }
    if (count != t.values->size()) {
      throw file_error(path, "tensor \"" + t.name + "\": shape " + shape_string(t.shape) +
                                 " does not match its " + std::to_string(t.values->size()) +
                                 " values");
    }
    const uint64_t bytes = uint64_t(count) * 4;
    header[t.name] = {
        {"dtype", "F32"}, {"shape", t.shape}, {"data_offsets", {offset, offset + bytes}}};
    offset += bytes;
  }
  std::string text = header.dump();
  // Data starts 8-byte aligned, as the reference writer pads the header with spaces.
  text.append((8 - text.size() % 8) % 8, ' ');
  StagedOutput output;
  const std::string temporary = output.stage(path);
  {
    std::ofstream out(temporary, std::ios::binary);
    char length[8];
    for (int i = 0; i < 8; ++i) length[i] = char((uint64_t(text.size()) >> (8 * i)) & 0xff);
    out.write(length, 8);
    out << text;
    for (const SafetensorsTensor& t : tensors) {
      out.write(reinterpret_cast<const char*>(t.values->data()),
                std::streamsize(t.values->size() * 4));
    }
    out.close();  // the last flush is where a full disk shows
    if (!out) throw file_error(path, std::string("cannot write (") + std::strerror(errno) + ")");
  }
  output.commit();
}

}  // namespace meshinv::nn
