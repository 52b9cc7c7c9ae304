#pragma once
// Novel-view fidelity (method-reference §8 protocol): the 12-view evaluation turntable of the
// reconstruction against the same 12 views of the ground-truth asset. Both meshes are in one
// frame (the canonical frame, after camera_alignment.h) and share one centre, so their pictures
// are pixel-comparable; the reference centres each mesh at its own vertex mean instead, which for
// two meshes with different vertex distributions would shift one render against the other. Views
// are the turntable's (R0, azimuth steps about y, scale 0.7, no translation), white background,
// textures in [−1, 1], no shading (the texture colour, as the reference renders it); the asset is
// drawn two-sided (real assets are not consistently oriented). Per view:
//   PSNR and SSIM (geometry/metrics) of the two white-background pictures over the union of the
//   two hard masks; mask IoU of the hard masks (method-reference §8 formula).
#include <Eigen/Core>
#include <vector>

#include "core/render/render_settings.h"
#include "geometry/image.h"
#include "geometry/mesh_arrays.h"
#include "geometry/planar_map.h"

namespace meshinv::evaluation {

struct ViewComparison {
  int azimuth_degrees = 0;
  double psnr = 0, ssim = 0, mask_iou = 0;
};

struct NovelViewComparison {
  std::vector<ViewComparison> views;
  double psnr = 0, ssim = 0, mask_iou = 0;                         // means over the views
  std::vector<Image> reconstruction_pictures, reference_pictures;  // RGB in [0, 1], per view
};

struct NovelViewOptions {
  int size = 256;  // method-reference §4: evaluation renders are 256²
  int views = 12;  // render::kTurntableViews
  int threads = 0;
};

// `centre` (canonical frame) is subtracted from both meshes' vertices. Throws meshinv::Error when
// a view shows neither mesh.
NovelViewComparison compare_novel_views(const MeshArrays& reconstruction,
                                        const PlanarMap& reconstruction_texture,
                                        const MeshArrays& reference,
                                        const PlanarMap& reference_texture,
                                        const Eigen::Vector3f& centre,
                                        const NovelViewOptions& options = {});

}  // namespace meshinv::evaluation
