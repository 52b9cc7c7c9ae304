#include "geometry/image_io.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <filesystem>

#include "geometry/atomic_output.h"
#include "geometry/error.h"

namespace meshinv {
namespace {

std::string lowercase_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext;
}

Image single_channel(const Image& image, int channel) {
  Image out(image.width, image.height, 1);
  for (size_t i = 0; i < out.pixels.size(); ++i) {
    out.pixels[i] = image.pixels[i * size_t(image.channels) + size_t(channel)];
  }
  return out;
}

Image drop_to_rgb(const Image& image) {
  if (image.channels == 3) return image;
  Image rgb(image.width, image.height, 3);
  for (size_t i = 0; i < size_t(image.width) * size_t(image.height); ++i) {
    for (int c = 0; c < 3; ++c) {
      // Grey images replicate their one channel.
      const int source = image.channels >= 3 ? c : 0;
      rgb.pixels[i * 3 + size_t(c)] = image.pixels[i * size_t(image.channels) + size_t(source)];
    }
  }
  return rgb;
}

int alpha_channel_of(const Image& image) {
  if (image.channels == 2) return 1;
  if (image.channels == 4) return 3;
  return -1;
}

}  // namespace

Image read_image(const std::string& path) {
  if (!std::filesystem::exists(path)) throw file_error(path, "no such file");
  auto input = OIIO::ImageInput::open(path);
  if (!input) {
    throw file_error(path, "cannot read as an image (" + OIIO::geterror() + ")");
  }
  const OIIO::ImageSpec& spec = input->spec();
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) {
    throw file_error(path, "image has no pixels");
  }
  Image image(spec.width, spec.height, spec.nchannels);
  if (!input->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.pixels.data())) {
    throw file_error(path, "cannot decode the image (" + input->geterror() + ")");
  }
  return image;
}

void write_image(const std::string& path, const Image& image) {
  if (image.width <= 0 || image.height <= 0 || image.channels <= 0) {
    throw file_error(path, "refusing to write an empty image");
  }
  StagedOutput output;
  const std::string temporary = output.stage(path);
  auto out = OIIO::ImageOutput::create(path);
  if (!out) throw file_error(path, "unsupported image format '" + lowercase_extension(path) + "'");
  const bool is_float_format = lowercase_extension(path) == ".exr";
  OIIO::ImageSpec spec(image.width, image.height, image.channels,
                       is_float_format ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::UINT8);
  if (image.channels == 4 || image.channels == 2) spec.alpha_channel = image.channels - 1;
  if (!out->open(temporary, spec) ||
      !out->write_image(OIIO::TypeDesc::FLOAT, image.pixels.data()) || !out->close()) {
    throw file_error(path, "cannot write the image (" + out->geterror() + ")");
  }
  output.commit();
}

Image read_mask(const std::string& path) { return single_channel(read_image(path), 0); }

Image alpha_mask(const Image& image, const std::string& path) {
  const int alpha = alpha_channel_of(image);
  if (alpha < 0) {
    throw file_error(path, "has no alpha channel to use as the mask; give a mask file");
  }
  return single_channel(image, alpha);
}

PhotoAndMask read_photo_and_mask(const std::string& photo_path,
                                 const std::optional<std::string>& mask_path) {
  const Image photo = read_image(photo_path);
  PhotoAndMask result{drop_to_rgb(photo),
                      mask_path ? read_mask(*mask_path) : alpha_mask(photo, photo_path)};
  const std::string& mask_name = mask_path ? *mask_path : photo_path;
  if (result.mask.width != photo.width || result.mask.height != photo.height) {
    throw file_error(mask_name, "mask is " + std::to_string(result.mask.width) + "x" +
                                    std::to_string(result.mask.height) + " but the photo " +
                                    photo_path + " is " + std::to_string(photo.width) + "x" +
                                    std::to_string(photo.height));
  }
  const bool has_foreground = std::any_of(result.mask.pixels.begin(), result.mask.pixels.end(),
                                          [](float m) { return m > kMaskThreshold; });
  if (!has_foreground) throw file_error(mask_name, "mask is empty (no foreground pixel)");
  return result;
}

}  // namespace meshinv
