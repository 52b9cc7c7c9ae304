#pragma once
// The key figures of a reconstruction or of a photo projection as short lines for a user, one
// figure each, then the warnings: what the MeshLab plugin shows in its log after a filter.
#include <string>
#include <vector>

#include "core/reconstruction/photo_projection.h"
#include "core/reconstruction/reconstruction_job.h"

namespace meshinv::reconstruction {

// Mask IoU, losses, camera, z, timings with the generator products' precision, the mesh's
// checks and where the files are (`folder`).
std::vector<std::string> reconstruction_summary(const JobOutcome& outcome,
                                                const std::string& folder);

// The visible fraction, the texture written (`texture_size`² at `path`), where the mask came
// from and the segmentation's warnings.
std::vector<std::string> projection_summary(const PhotoProjection& projection, int texture_size,
                                            const std::string& path);

}  // namespace meshinv::reconstruction
