#include "core/reconstruction/photo_projection.h"

#include "core/reconstruction/reconstruction_files.h"
#include "geometry/atomic_output.h"
#include "geometry/camera_json.h"
#include "geometry/error.h"
#include "geometry/image_io.h"

namespace meshinv::reconstruction {

PhotoProjection project_photo_file(const Mesh& mesh, const PhotoProjectionRequest& request,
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
  const WeakPerspectiveCamera<float> camera = read_camera_json(request.camera);
  JobSegmenter segmenter;  // loaded only when the photo has neither a mask nor alpha
  const JobMask input = read_job_mask(request.photo, request.mask, segmenter);
  cancellation.throw_if_requested();
  TextureProjectionOptions options;
  options.width = options.height = request.texture_size;
  PhotoProjection projection{
      project_photo_to_texture(mesh, camera, input.images.photo, input.images.mask, options),
      input.origin};
  cancellation.throw_if_requested();
  StagedOutput staged;
  write_image(staged.stage(request.output), projection.texture.texture);
  staged.commit();
  return projection;
}

}  // namespace meshinv::reconstruction
