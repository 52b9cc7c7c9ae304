#include "core/dataset/item_seed.h"

namespace meshinv::dataset {

uint32_t asset_id_hash(const std::string& id) {
  uint32_t h = 2166136261u;
  for (const unsigned char c : id) h = (h ^ c) * 16777619u;
  return h;
}

std::mt19937 item_rng(uint32_t seed, const std::string& asset, int view) {
  std::seed_seq sequence{seed, asset_id_hash(asset), uint32_t(view)};
  return std::mt19937(sequence);
}

}  // namespace meshinv::dataset
