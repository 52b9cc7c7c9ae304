#pragma once
// The report's "fid" section of an evaluation run with --inception (docs/evaluation.md): FID_1,
// FID_10 and FID_12 (fid_protocol.h) over the done items whose features came from the same
// weights at the same input size, or why there is none.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/evaluation/inception_features.h"

namespace meshinv::evaluation {

// The identity of a run's Inception-v3 weights: what an item's features must match to enter the
// run's FID. A sharded run records it, so that the join computes the FID without the network.
struct FidWeights {
  std::string path, hash;
  int input_size = 0;

  // item.json's "inception": the hash and input size.
  nlohmann::ordered_json identity() const;
  // The report's "weights": path, hash and input size; read back by from_json.
  nlohmann::ordered_json json() const;
  static FidWeights from_json(const nlohmann::ordered_json& json);
};

// The FID feature extractor of a run, and its weights' identity.
struct FidNetwork {
  std::string path, hash;
  InceptionFeatures network;

  FidWeights weights() const { return {path, hash, network.input_size()}; }
  nlohmann::ordered_json identity() const { return weights().identity(); }
};

// The converted Inception-v3 `weights` (tools/convert_inception.py) at input side `size`, hashed.
// Throws meshinv::Error naming the file for a bad one.
FidNetwork load_fid_network(const std::string& weights, int size);

// One line for the user: the three FIDs and their item count, or why they were skipped.
std::string fid_summary_line(const nlohmann::ordered_json& fid);

// `fid`: null for a run without --inception (the section then says how to get one). `records`:
// the done items' item.json; their features are read from items_folder/<id>/. Throws
// meshinv::Error naming a feature file that cannot be read.
nlohmann::ordered_json fid_report(const FidWeights* fid,
                                  const std::vector<nlohmann::ordered_json>& records,
                                  const std::string& items_folder);

}  // namespace meshinv::evaluation
