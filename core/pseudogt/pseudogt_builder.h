#pragma once
// A pseudo-GT build (method-reference §7; docs/pseudogt.md): every input refused before any fit
// (pseudogt_inputs.h's refusal), then the rest fitted and written in parallel, per view (items in
// parallel) or per asset (assets in parallel, in order of first appearance), finished items and
// assets of an earlier run kept. A bad item is skipped with its reason; nothing here throws for
// one item's or one asset's problem.
#include <functional>
#include <vector>

#include "core/pseudogt/pseudogt_inputs.h"
#include "core/pseudogt/pseudogt_item.h"
#include "core/pseudogt/shape_fits.h"

namespace meshinv::pseudogt {

struct PseudoGtBuild {
  std::vector<ItemOutcome> outcomes;  // one per input
  std::vector<AssetFit> assets;       // per-asset fits, in order of first appearance
  double wall_seconds = 0;            // of the fits (after the refusals)
  size_t attempted = 0;               // inputs not refused before any fit
};

// Called once per decided group of inputs (the refused ones first, then each item or asset) with
// their indices and every outcome so far, one call at a time, from the working threads.
using FinishedItems =
    std::function<void(const std::vector<size_t>& indices, const std::vector<ItemOutcome>&)>;

PseudoGtBuild build_pseudogt_items(const PseudoGtSettings& s,
                                   const std::vector<PseudoGtInput>& inputs, int threads,
                                   const FinishedItems& finished);

}  // namespace meshinv::pseudogt
