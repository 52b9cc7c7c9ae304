#pragma once
// `meshinv pseudogt join SET/` (issue 21, docs/pseudogt.md): the records of a sharded build
// (pseudogt_set.h's shards/<i>-of-<N>/, written by pseudogt_summary.h) made into the set's
// manifest, report, contact sheet and shapes.png by the writer of an unsharded run, from the
// same outcomes in the same order, so the two sets differ in timings only. The shards have put
// the items and asset records in place already; the join reads the dataset manifest again for
// the rows' order, classes and gt_meshes (the shape metrics, which span the set, are made here).
#include <filesystem>

#include "core/pseudogt/pseudogt_summary.h"

namespace meshinv::pseudogt {

struct JoinedSet {
  PseudoGtSummary summary;
  int shards = 0;
  size_t items = 0;
  double wall_seconds = 0;  // the longest shard's: they run side by side
};

// `threads`: of the shape metrics. Throws meshinv::Error when SET/shards/ holds no record,
// records of different shard counts (naming them), lacks shards (naming each i/N), holds a record
// made with other options than shard 0's (naming both files and the option), or one whose rows
// are not those the dataset manifest gives its shard now.
JoinedSet join_pseudogt_shards(const std::filesystem::path& set, int threads);

}  // namespace meshinv::pseudogt
