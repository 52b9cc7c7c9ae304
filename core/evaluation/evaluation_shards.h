#pragma once
// A sharded evaluation (issue 21). Each `meshinv evaluate --shard i/N` run writes its items and a
// record of its own, shards/<i>-of-<N>.json (its header, its failures, the FID weights' identity),
// never the run's report.json: concurrent shards would each rewrite that with the items they had
// seen. `meshinv evaluate join` then writes the report over every shard's items, as one unsharded
// run over the same rows writes it, with the FID computed from the items' stored features.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/evaluation/evaluation_header.h"
#include "core/evaluation/evaluation_run.h"
#include "core/evaluation/fid_report.h"
#include "core/scaleout/shard.h"

namespace meshinv::evaluation {

// output/shards/<i>-of-<N>.json.
std::string shard_record_path(const std::string& output, scaleout::Shard shard);

// Writes this shard's record (atomically). `header`: evaluation_header of this run; `fid`: the
// run's Inception weights, null without --inception.
void write_shard_record(const std::string& output, const RunSelection& selection,
                        const nlohmann::ordered_json& header, const RunOutcome& outcome,
                        const FidWeights* fid);

struct JoinedEvaluation {
  nlohmann::ordered_json report;  // as written to report.json
  DoneRows done;
  std::vector<std::string> shards;       // "i/N" of the records found
  std::vector<scaleout::Shard> missing;  // the shards without a record
};

// Reads output/shards/*.json and writes output/report.json, report.md and grid.png (up to
// `grid_items` rows) over the manifest rows the shards selected. Throws meshinv::Error when there
// is no record, when two records come from different runs (another manifest, model, method, option
// or shard count: naming both files and the field), and, unless `allow_missing` (their rows are
// then pending), when a shard's record is missing (naming which).
JoinedEvaluation join_evaluation_shards(const std::string& output, int grid_items,
                                        bool allow_missing);

}  // namespace meshinv::evaluation
