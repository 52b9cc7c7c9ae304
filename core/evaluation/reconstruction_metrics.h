#pragma once
// Every metric of one reconstruction of a dataset picture against the picture's ground truth
// (docs/evaluation.md):
// - mask IoU against the input mask: the inversion's own (method-reference §8: the pre-processed
//   256² crop mask vs the final hard render);
// - mask IoU against the ground-truth mask: the reconstruction rendered with its final camera
//   into the whole photo at the photo's size, hard mask vs the dataset mask (> 0.5);
// - after the known-camera alignment (camera_alignment.h): Chamfer-L2 and F-score@τ of the
//   surfaces, 3D IoU by voxelisation (exact for closed surfaces, a parity vote otherwise, marked);
// - novel views (novel_views.h): PSNR, SSIM and mask IoU over the 12 turntable views, about the
//   canonical origin (the asset's bounding-box centre).
#include <nlohmann/json.hpp>

#include "core/evaluation/novel_views.h"
#include "core/inversion/inverter.h"
#include "geometry/metrics/surface_chamfer.h"
#include "geometry/metrics/voxel_iou.h"

namespace meshinv::evaluation {

struct GroundTruth {
  MeshArrays mesh;                      // the canonical asset (wedge UVs)
  PlanarMap texture;                    // its texture in [−1, 1]
  WeakPerspectiveCamera<float> camera;  // of the whole photo (the dataset's camera)
  Image mask;                           // the dataset mask, photo size, one channel
};

struct ReconstructionMetricsOptions {
  metrics::SurfaceComparisonOptions surface;
  int voxel_resolution = metrics::kDefaultVoxelResolution;
  NovelViewOptions views;
};

struct MetricTimings {
  double mask = 0, surface = 0, voxels = 0, views = 0;
};

struct ReconstructionMetrics {
  double mask_iou_input = 0, mask_iou_ground_truth = 0;
  metrics::SurfaceComparison surface;
  metrics::VoxelIou voxels;
  NovelViewComparison views;
  MatrixX3fR aligned_vertices;  // #V by 3, the reconstruction in the canonical frame
  MetricTimings seconds;
};

// `reconstruction`: the inverter's template arrays (its vertices are replaced by the result's).
// `texture`: the texture the reconstruction was written with (ReconstructionOutput::texture, the
// photo texture by default), which the novel views render: they measure what the user gets.
// `mode`: the inversion's quaternion mode. Throws meshinv::Error from the metrics (a surface of
// zero area, a view that shows nothing).
ReconstructionMetrics evaluate_reconstruction(const inversion::InversionResult& result,
                                              const PlanarMap& texture,
                                              const MeshArrays& reconstruction, QuaternionMode mode,
                                              const GroundTruth& truth,
                                              const ReconstructionMetricsOptions& options);

// The metrics as JSON (fixed key order; timings in seconds under "seconds").
nlohmann::ordered_json metrics_json(const ReconstructionMetrics& metrics);

}  // namespace meshinv::evaluation
