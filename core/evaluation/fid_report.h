#pragma once
// The report's "fid" section of an evaluation run with --inception (docs/evaluation.md): FID_1,
// FID_10 and FID_12 (fid_protocol.h) over the done items whose features came from the same
// weights at the same input size, or why there is none.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/evaluation/inception_features.h"

namespace meshinv::evaluation {

// The FID feature extractor of a run, and its weights' identity.
struct FidNetwork {
  std::string path, hash;
  InceptionFeatures network;

  // What an item's features must match to enter this run's FID (its item.json "inception").
  nlohmann::ordered_json identity() const;
};

// The converted Inception-v3 `weights` (tools/convert_inception.py) at input side `size`, hashed.
// Throws meshinv::Error naming the file for a bad one.
FidNetwork load_fid_network(const std::string& weights, int size);

// `fid`: null for a run without --inception (the section then says how to get one). `records`:
// the done items' item.json; their features are read from items_folder/<id>/. Throws
// meshinv::Error naming a feature file that cannot be read.
// One line for the user: the three FIDs and their item count, or why they were skipped.
std::string fid_summary_line(const nlohmann::ordered_json& fid);

nlohmann::ordered_json fid_report(const FidNetwork* fid,
                                  const std::vector<nlohmann::ordered_json>& records,
                                  const std::string& items_folder);

}  // namespace meshinv::evaluation
