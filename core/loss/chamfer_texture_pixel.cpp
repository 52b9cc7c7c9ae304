#include "core/loss/chamfer_texture_pixel.h"

#include <string>

#include "core/loss/point_sampling.h"
#include "geometry/error.h"

namespace meshinv::loss {

namespace {

std::string size_text(const Image& image) {
  return std::to_string(image.width) + "x" + std::to_string(image.height) + "x" +
         std::to_string(image.channels);
}

void check_pair(const Image& image, const Image& mask, const char* what) {
  if (image.channels != 3) {
    throw Error(std::string("Chamfer texture: the ") + what + " image must have 3 channels, not " +
                std::to_string(image.channels));
  }
  if (mask.channels < 1 || mask.width != image.width || mask.height != image.height) {
    throw Error(std::string("Chamfer texture: the ") + what + " mask is " + size_text(mask) +
                " but the image is " + size_text(image));
  }
}

}  // namespace

TexturePoints target_pixel_points(const Image& image, const Image& mask) {
  check_pair(image, mask, "target");
  const MaskPoints points = mask_points(mask);
  TexturePoints target{points.positions, Eigen::MatrixXd(points.positions.rows(), 3)};
  for (Eigen::Index i = 0; i < points.positions.rows(); ++i) {
    const size_t pixel = size_t(points.pixels[size_t(i)]);
    for (int c = 0; c < 3; ++c) target.attributes(i, c) = image.pixels[pixel * 3 + size_t(c)];
  }
  return target;
}

ChamferTexturePixel::ChamferTexturePixel(const Image& target_image, const Image& target_mask,
                                         const ChamferTextureSettings& settings, std::uint64_t seed)
    : width_(target_image.width),
      height_(target_image.height),
      target_(target_pixel_points(target_image, target_mask)),
      chamfer_(settings, seed) {}

const ChamferTextureValue& ChamferTexturePixel::evaluate(const Image& rendered,
                                                         const Image& rendered_mask,
                                                         Image* gradient,
                                                         const ChamferDirections& directions) {
  check_pair(rendered, rendered_mask, "rendered");
  if (rendered.width != width_ || rendered.height != height_) {
    throw Error("Chamfer texture: the rendered image is " + size_text(rendered) +
                " but the target is " + std::to_string(width_) + "x" + std::to_string(height_));
  }
  prediction_.positions = mask_points(rendered_mask).positions;
  prediction_.attributes = sample_at_points(rendered, prediction_.positions);
  const ChamferTextureValue& value = chamfer_.evaluate(prediction_, target_, directions);
  if (gradient) {
    *gradient = Image(rendered.width, rendered.height, 3);
    sample_at_points_adjoint(value.gradient, prediction_.positions, *gradient);
  }
  return value;
}

}  // namespace meshinv::loss
