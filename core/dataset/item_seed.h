#pragma once
// The dataset's reproducibility contract (docs/datasets.md): the random stream of a dataset item
// (its camera, then its background) depends only on the run's seed, the asset's id and the view
// index; not on the table order, the thread count or which items an earlier run finished. So a
// dataset is reproducible from its seed, and reruns, resumed runs and any thread count give the
// same files.
#include <cstdint>
#include <random>
#include <string>

namespace meshinv::dataset {

// FNV-1a of the asset id (32 bits).
uint32_t asset_id_hash(const std::string& id);

// The generator of item `view` of `asset`: std::seed_seq{seed, asset_id_hash(asset), view}.
std::mt19937 item_rng(uint32_t seed, const std::string& asset, int view);

}  // namespace meshinv::dataset
