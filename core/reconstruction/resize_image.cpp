#include "core/reconstruction/resize_image.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include "geometry/error.h"

namespace meshinv::reconstruction {

Image resize_image(const Image& image, int width, int height) {
  if (width < 1 || height < 1) {
    throw Error("cannot resize an image to " + std::to_string(width) + "x" +
                std::to_string(height));
  }
  if (image.width < 1 || image.height < 1 || image.channels < 1) {
    throw Error("cannot resize an empty image");
  }
  if (image.width == width && image.height == height) return image;
  namespace oiio = OIIO;
  const oiio::ImageSpec source_spec(image.width, image.height, image.channels,
                                    oiio::TypeDesc::FLOAT);
  // ImageBuf wraps the pixels without copying; it never writes to a source.
  const oiio::ImageBuf source(source_spec, const_cast<float*>(image.pixels.data()));
  const oiio::ImageSpec target_spec(width, height, image.channels, oiio::TypeDesc::FLOAT);
  oiio::ImageBuf target(target_spec);
  if (!oiio::ImageBufAlgo::resize(target, source)) {
    throw Error("resizing an image failed: " + target.geterror());
  }
  Image resized(width, height, image.channels);
  target.get_pixels(oiio::ROI::All(), oiio::TypeDesc::FLOAT, resized.pixels.data());
  return resized;
}

}  // namespace meshinv::reconstruction
