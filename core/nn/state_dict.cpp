#include "core/nn/state_dict.h"

namespace meshinv::nn {

void read_state(SafetensorsReader& reader, const std::vector<StateEntry>& entries) {
  for (const StateEntry& entry : entries) {
    reader.read(entry.name, entry.file_shape, *entry.tensor, entry.tensor->shape());
  }
  reader.check_all_read();
}

void write_state(const std::string& path, const std::map<std::string, std::string>& metadata,
                 const std::vector<StateEntry>& entries) {
  std::vector<SafetensorsTensor> tensors;
  for (const StateEntry& entry : entries)
    tensors.push_back({entry.name, entry.file_shape, entry.tensor});
  write_safetensors(path, metadata, tensors);
}

}  // namespace meshinv::nn
