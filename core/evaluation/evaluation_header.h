#pragma once
// The run-level fields of an evaluation's report.json (docs/evaluation.md), written before the
// summary and the items: the method, manifest and model, the FID section, the options that
// shaped the items (split, camera, inversion, loss weights, metric settings, the baseline's
// options), the row counts and what this run did.
#include <nlohmann/json.hpp>
#include <string>

#include "core/dataset/split.h"
#include "core/evaluation/item_evaluation.h"
#include "core/scaleout/shard.h"

namespace meshinv::evaluation {

// Which rows a run covers and how its cameras start.
struct RunSelection {
  std::string manifest;  // the manifest file as given
  dataset::Split split = dataset::Split::val;
  int limit = 0;                 // 0: every row of the split
  scaleout::Shard shard;         // this run does the rows k the shard owns
  std::string camera = "given";  // given (the dataset camera) or estimate
  std::string mask = "given";    // given (the manifest's masks) or auto (segmented, job_mask.h)
};

// What this run did.
struct RunCounts {
  size_t rows = 0;  // of the selection
  int pending = 0;  // rows neither done nor failed (other shards)
  int evaluated = 0;
  size_t failed = 0;
  double seconds = 0;
};

nlohmann::ordered_json evaluation_header(const reconstruction::ReconstructionMethod& method,
                                         const RunSelection& selection,
                                         const ItemSettings& settings,
                                         const nlohmann::ordered_json& fid,
                                         const RunCounts& counts);

}  // namespace meshinv::evaluation
