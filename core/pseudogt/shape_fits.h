#pragma once
// The two shape fits of a pseudo-GT build (docs/pseudogt.md): per view, each item's own mesh
// fitted to its mask; per asset, one mesh fitted to all the asset's usable views at once, every
// photo projected onto it, with a record (assets/<asset>.json) that lets a rerun keep a finished
// asset.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/pseudogt/pseudogt_inputs.h"
#include "core/pseudogt/pseudogt_item.h"

namespace meshinv::pseudogt {

// Per-view shape fit: the item's own mesh, and the item written.
ItemOutcome process_view(const PseudoGtSettings& s, const PseudoGtInput& input, Workers& w);

// The per-asset record (written after the asset's items): fit figures and every item's status,
// so that a rerun keeps the asset when all its items are finished.
struct AssetFit {
  std::string asset;
  bool done = false, resumed = false;
  nlohmann::json record;
};

// An asset finished by an earlier run: its record lists exactly `indices`' items, the ok ones
// finished. Fills their outcomes; false (and nothing filled) when the asset must be redone.
bool resume_asset(const PseudoGtSettings& s, const std::vector<PseudoGtInput>& inputs,
                  const std::vector<size_t>& indices, std::vector<ItemOutcome>& outcomes,
                  AssetFit& fit);

// One mesh fitted to every view. A view that makes the fit non-finite despite
// MeshFitter::prepare_view's check is found by fitting each view alone: those views are left out
// (`dropped`: their positions in `views`, ascending) and the rest fitted again. Throws
// meshinv::Error when the fit is not finite and no single view is to blame, or none is left.
MeshFit fit_shared_mesh(MeshFitter& fitter, const std::vector<FitView>& views,
                        std::vector<size_t>& dropped);

// Per-asset shape fit of `indices`' items. Items that cannot be read, or whose view alone makes
// the fit non-finite, are skipped (their reason naming the file); the asset is skipped when none
// is left.
void process_asset(const PseudoGtSettings& s, const std::vector<PseudoGtInput>& inputs,
                   const std::vector<size_t>& indices, std::vector<ItemOutcome>& outcomes,
                   AssetFit& fit, Workers& w);

}  // namespace meshinv::pseudogt
