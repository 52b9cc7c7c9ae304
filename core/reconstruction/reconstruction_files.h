#pragma once
// The files of one reconstruction (docs/reconstruction.md), shared by `meshinv reconstruct` and
// the MeshLab plugin: the output mesh (the template with the inverted vertices, welded, checked,
// optionally subdivided, wedge UVs kept) as mesh.obj + mesh.mtl + mesh.png and mesh.ply, then
// report.json, turntable.png, overlay.png, loss.svg, camera.json, z.npy and, for a segmented
// mask, mask.png.
#include <string>

#include "core/inversion/direct_fit.h"
#include "core/inversion/inverter.h"
#include "core/reconstruction/input_view.h"
#include "core/reconstruction/job_mask.h"
#include "core/reconstruction/output_frame.h"
#include "core/reconstruction/photo_texture.h"
#include "core/reconstruction/reconstruction_report.h"
#include "core/reconstruction/staging_folder.h"
#include "geometry/image_io.h"
#include "geometry/mesh.h"
#include "geometry/postprocess/postprocess.h"

namespace meshinv::reconstruction {

inline constexpr int kMaxTextureSize = 8192;  // pixels per side of a written texture

struct ReconstructionOutputOptions {
  postprocess::PostprocessOptions mesh;  // weld (on), subdivision levels and scheme
  // Side of mesh.png in pixels; 0: kDefaultPhotoTextureSize for the photo texture (which needs an
  // even size), the method's own for the generated one.
  int texture_size = 0;
  TextureSource texture = TextureSource::photo;  // --texture
  OutputFrame frame = OutputFrame::upright;      // of mesh.obj / mesh.ply and camera.json
};

struct ReconstructionOutput {
  Mesh mesh;  // as written, with wedge UVs
  PlanarMap texture;     // the texture written as mesh.png, in the renderer's layout
  TextureSummary texture_summary;
  InputView input_view;  // the render with the solved camera that overlay.png shows
  postprocess::PostprocessReport mesh_checks;
  std::string mesh_path, texture_path, report_path;  // in the output folder, once committed
};

// The files write_reconstruction may write, report.json the done marker: the StagingFolder of a
// reconstruction replaces an earlier one's files, z.npy included when the new run has no z.
FolderContents reconstruction_folder_contents();

// Throws meshinv::Error naming the option: texture size outside [0, kMaxTextureSize] or odd for
// the photo texture, subdivision levels outside [0, postprocess::kMaxSubdivisionLevels].
void validate(const ReconstructionOutputOptions& options);

// Builds the output mesh of `result` on `template_mesh` (the inverter's or the direct fitter's),
// writes every file into `staging` (report.json last; z.npy only for a result with a z) without
// committing it: the caller commits, after adding files of its own if it has any. `original`: the
// photo and mask as read (full resolution), which the photo texture is projected from. `no_prior`:
// the baseline's options for a no-prior result (the report has no model then). `mask_origin`:
// report.json's mask_source, and a segmented mask is written as mask.png (the user has it in no
// other file). Throws
// meshinv::Error naming the file that could not be written, or from post-processing.
ReconstructionOutput write_reconstruction(StagingFolder& staging, const Mesh& template_mesh,
                                          const inversion::InversionResult& result,
                                          const inversion::InversionOptions& options,
                                          const std::string& photo, const PhotoAndMask& original,
                                          const ModelIdentity& model,
                                          const ReconstructionOutputOptions& output_options,
                                          const inversion::DirectFitOptions* no_prior = nullptr,
                                          const MaskOrigin* mask_origin = nullptr);

}  // namespace meshinv::reconstruction
