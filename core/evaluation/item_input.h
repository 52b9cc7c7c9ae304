#pragma once
// One dataset row's inputs for the evaluation (docs/evaluation.md), read and checked before the
// long inversion: the photo and mask, and the ground truth (dataset camera, canonical asset mesh
// with its texture, the mask).
#include <string>

#include "core/dataset/dataset_manifest.h"
#include "core/evaluation/reconstruction_metrics.h"
#include "geometry/image_io.h"

namespace meshinv::evaluation {

// The largest coordinate magnitude a ground-truth mesh may have. The dataset's assets are in a
// canonical frame (bounding-box centre at the origin, largest half-extent 1); far larger values
// are a broken file, and they make the voxel IoU's exact predicates (CGAL's filtered fallback to
// exact arithmetic) run without end (finding F3).
inline constexpr double kMaxGroundTruthCoordinate = 1e6;

struct ItemInput {
  PhotoAndMask photo;
  GroundTruth truth;
};

// The row's files, relative to `root` (the manifest's folder). Throws meshinv::Error naming the
// file and the problem: a missing or unreadable file of any kind (errors other than
// meshinv::Error, e.g. out of memory or a folder given as a file, are reported against the file
// being read), a row without gt_mesh, a gt_mesh without texture coordinates or texture, or with
// a vertex coordinate that is not finite or beyond ±kMaxGroundTruthCoordinate.
ItemInput read_item_input(const std::string& root, const dataset::DatasetRow& row);

// Throws meshinv::Error naming `path`, the vertex and its coordinate, for the first vertex with a
// non-finite coordinate or one beyond ±kMaxGroundTruthCoordinate.
void check_ground_truth_vertices(const std::string& path, const MatrixX3fR& vertices);

}  // namespace meshinv::evaluation
