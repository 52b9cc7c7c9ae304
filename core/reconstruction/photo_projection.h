#pragma once
// A photo projected through its camera onto a mesh's texture atlas and written as an RGBA PNG
// (alpha 255 = seen, 0 = not): the partial texture of `meshinv pseudogt` for one image, as the
// MeshLab plugin's "project" filter asks for it (geometry/texture_projection.h does the work).
// The mask follows the reconstruction's precedence (job_mask.h): given, else the photo's alpha,
// else segmented.
#include <optional>
#include <string>

#include "core/reconstruction/job_mask.h"
#include "geometry/cancellation.h"
#include "geometry/mesh.h"
#include "geometry/texture_projection.h"

namespace meshinv::reconstruction {

struct PhotoProjectionRequest {
  std::string photo;                // RGB(A) image file
  std::optional<std::string> mask;  // silhouette image; none: the alpha, else segmented
  std::string camera;               // camera JSON mapping the mesh onto the photo's NDC
  int texture_size = 512;           // side of the texture in pixels, in [2, kMaxTextureSize]
  std::string output;               // the PNG to write
};

struct PhotoProjection {
  ProjectedTexture texture;
  MaskOrigin mask;  // where the mask came from
};

// Reads the photo, mask and camera, projects the photo onto `mesh` (wedge UVs) and writes the
// texture to request.output (atomically: whole or not at all). `cancellation` is polled between
// the steps. Throws meshinv::Error naming the user's file or the problem (a missing camera, a
// texture size out of range, read_job_mask's refusals), or Cancelled.
PhotoProjection project_photo_file(const Mesh& mesh, const PhotoProjectionRequest& request,
                                   const Cancellation& cancellation = {});

}  // namespace meshinv::reconstruction
