#pragma once
// The reconstruction seen as the photo sees it (issue 19): the written mesh (in the model's
// canonical frame) rendered opaque with the solved camera and the written texture at the
// pre-processed crop's size, and its fidelity to the photo crop inside both masks
// (core/evaluation/input_view_fidelity.h). overlay.png shows it; report.json and evaluate's
// item.json give the numbers.
#include <nlohmann/json.hpp>
#include <optional>

#include "core/evaluation/input_view_fidelity.h"
#include "core/inversion/inverter.h"
#include "geometry/mesh_arrays.h"
#include "geometry/planar_map.h"

namespace meshinv::reconstruction {

struct InputView {
  Image picture;  // crop size × 3: the render's colours (texture x/2 + 1/2), white elsewhere
  Image mask;     // crop size × 1: the render's hard silhouette
  std::optional<evaluation::InputViewFidelity> fidelity;  // none: the masks do not meet
};

// Renders `mesh` with `texture` (values in [−1, 1]) through result.camera (in `options`'
// quaternion mode, on `options.threads`) and compares it with result.input.
InputView render_input_view(const MeshArrays& mesh, const PlanarMap& texture,
                            const inversion::InversionResult& result,
                            const inversion::InversionOptions& options);

// {"pixels", "psnr", "ssim", "mean_colour_error", "render_mean_rgb", "photo_mean_rgb",
// "ssim_window"} ("psnr": null when the render and the photo agree exactly, +∞ dB); {"pixels": 0,
// "note"} when the masks do not meet.
nlohmann::ordered_json input_view_json(
    const std::optional<evaluation::InputViewFidelity>& fidelity);

}  // namespace meshinv::reconstruction
