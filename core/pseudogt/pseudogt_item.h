#pragma once
// One item of a pseudo-GT set (pseudogt_set.h's items/<id>/): its photo, mask and camera read and
// checked for the fit, the photo projected onto the fitted mesh (Embree visibility) and the
// item's files written, item.json last; or an item finished by an earlier run, recognised.
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "core/pseudogt/mesh_fit.h"
#include "core/pseudogt/pseudogt_inputs.h"
#include "geometry/image_io.h"
#include "geometry/texture_projection.h"

namespace meshinv::pseudogt {

struct ItemOutcome {
  bool ok = false, resumed = false;
  std::string reason;  // why the item was not made
  double fit_iou = 0, visible_fraction = 0;
  double fit_seconds = 0, projection_seconds = 0, total_seconds = 0;
  nlohmann::json agreement;  // with compare_visibility
};

// The item's photo, mask and camera, checked for the fit.
struct ViewInput {
  PhotoAndMask photo;
  WeakPerspectiveCamera<float> camera;
};

// Throws meshinv::Error for a row without photo or camera, an unreadable file (naming it) or a
// photo that is not square.
ViewInput read_view(const PseudoGtInput& input);

// The view's part in a fit; a refusal names the file at fault (the mask, or the photo whose
// alpha is the mask, or the camera).
FitView prepare_fit_view(const MeshFitter& fitter, const PseudoGtInput& input,
                         const ViewInput& view);

// What a fit gives one item: its mesh (shared by the asset's items in a per-asset fit).
struct ItemShape {
  const MatrixX3fR* vertices = nullptr;
  const PlanarMap* mesh_map = nullptr;
  double fit_iou = 0, final_fit_loss = 0, fit_seconds = 0;
};

// One thread's fitter and projector, made on the thread's first item.
struct Workers {
  std::unique_ptr<MeshFitter> fitter;
  std::unique_ptr<TextureProjector> projector;
};

// Projects the photo onto the item's mesh and writes the item's files (item.json last, all
// staged and committed together). Throws meshinv::Error when no texel sees the photo.
ItemOutcome write_item(const PseudoGtSettings& s, const PseudoGtInput& input, const ViewInput& view,
                       const ItemShape& shape, Workers& w);

// A finished item from an earlier run: its item.json (written last) and every file it lists, at
// this run's resolution and shape fit (sets from before --shape-fit existed are per-view).
std::optional<ItemOutcome> finished_outcome(const PseudoGtSettings& s, const PseudoGtInput& input);

}  // namespace meshinv::pseudogt
