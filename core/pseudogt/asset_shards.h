#pragma once
// Which dataset rows one shard of a pseudo-GT build runs (issue 21, docs/pseudogt.md): the
// split's assets numbered 0..A-1 in order of first appearance in the manifest, and every row of
// the assets a with a mod N = i. By asset, not by row, because a per-asset fit is one mesh for
// all the asset's rows and one record (assets/<asset>.json): split over two shards it would be
// fitted twice, to different views, and both would write the record.
#include <vector>

#include "core/pseudogt/pseudogt_inputs.h"
#include "core/scaleout/shard.h"

namespace meshinv::pseudogt {

// Per input, its asset's number: 0 for the first asset of the manifest, and so on. First
// appearance rather than the names' order: the build's asset loop runs in that order too, and it
// is stable for a given manifest and split (every shard reads the same rows).
std::vector<size_t> asset_numbers(const std::vector<PseudoGtInput>& inputs);

// The inputs `shard` runs, in manifest order (none when it has no asset: N beyond the assets).
std::vector<PseudoGtInput> shard_inputs(const std::vector<PseudoGtInput>& inputs,
                                        const scaleout::Shard& shard);

}  // namespace meshinv::pseudogt
