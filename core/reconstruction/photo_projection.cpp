#include "core/reconstruction/photo_projection.h"

#include "core/reconstruction/reconstruction_files.h"
#include "geometry/atomic_output.h"
#include "geometry/camera_json.h"
#include "geometry/error.h"
#include "geometry/image_io.h"

namespace meshinv::reconstruction {

ProjectedTexture project_photo_file(const Mesh& mesh, const PhotoProjectionRequest& request,
                                    const Cancellation& cancellation) {
  cancellation.throw_if_requested();
  if (request.photo.empty()) throw Error("no photo given");
  if (request.camera.empty()) {
    throw Error("no camera given: the projection needs the photo's camera");
  }
  if (request.texture_size < 2 || request.texture_size > kMaxTextureSize) {
    throw Error("texture size must be in [2, " + std::to_string(kMaxTextureSize) + "], got " +
                std::to_string(request.texture_size));
  }
  const PhotoAndMask input = read_photo_and_mask(request.photo, request.mask);
  const WeakPerspectiveCamera<float> camera = read_camera_json(request.camera);
  cancellation.throw_if_requested();
  TextureProjectionOptions options;
  options.width = options.height = request.texture_size;
  const ProjectedTexture projected =
      project_photo_to_texture(mesh, camera, input.photo, input.mask, options);
  cancellation.throw_if_requested();
  StagedOutput staged;
  write_image(staged.stage(request.output), projected.texture);
  staged.commit();
  return projected;
}

}  // namespace meshinv::reconstruction
