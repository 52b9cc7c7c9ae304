#include "core/render/render_files.h"

#include "geometry/atomic_output.h"
#include "geometry/image_io.h"
#include "geometry/texture_image.h"

namespace meshinv::render {

Image rgba_picture(const RenderResult& result) {
  Image picture(result.image.width, result.image.height, 4);
  for (size_t p = 0; p < result.hard_mask.pixels.size(); ++p) {
    for (int c = 0; c < 3; ++c) {
      picture.pixels[p * 4 + size_t(c)] = image_value(result.image.pixels[p * 3 + size_t(c)]);
    }
    picture.pixels[p * 4 + 3] = result.hard_mask.pixels[p];
  }
  return picture;
}

void write_render_files(const RenderResult& result, const RenderFiles& files) {
  StagedOutput staged;
  write_image(staged, files.picture, rgba_picture(result));
  if (files.hard_mask) write_image(staged, *files.hard_mask, result.hard_mask);
  if (files.soft_mask) write_image(staged, *files.soft_mask, result.soft_mask);
  staged.commit();
}

}  // namespace meshinv::render
