#include "geometry/image_io.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <utility>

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

// The pixel data read_image allocates (as floats) before decoding comes from the file's header,
// so a small file can claim any size. Photos are inverted at 256², textures are at most 4096² RGBA
// (2²⁶ values); these bounds leave ample room above that and keep one image under 1 GiB.
constexpr int64_t kMaxImageSide = 16384;
constexpr int64_t kMaxImageValues = int64_t(1) << 28;

void check_header_size(const OIIO::ImageSpec& spec, const std::string& path) {
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) {
    throw file_error(path, "image has no pixels");
  }
  const std::string size = std::to_string(spec.width) + "x" + std::to_string(spec.height) + "x" +
                           std::to_string(spec.nchannels);
  if (spec.width > kMaxImageSide || spec.height > kMaxImageSide) {
    throw file_error(path, "image header says " + size +
                               " (width x height x channels); sides of "
                               "at most 16384 pixels are read");
  }
  if (int64_t(spec.width) * spec.height * spec.nchannels > kMaxImageValues) {
    throw file_error(path, "image header says " + size +
                               " (width x height x channels); at most "
                               "2^28 values (1 GiB as floats) are read");
  }
}

// OIIO's messages name the file it was given: the staged temporary, which the user never sees.
std::string user_message(std::string message, const std::string& temporary,
                         const std::string& path) {
  for (size_t at = message.find(temporary); at != std::string::npos;
       at = message.find(temporary, at + path.size())) {
    message.replace(at, temporary.size(), path);
  }
  return message;
}

void write_bytes(const std::string& temporary, const std::vector<unsigned char>& bytes,
                 const std::string& path) {
  std::ofstream file(temporary, std::ios::binary);
  file.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  file.close();
  if (!file)
    throw file_error(path, std::string("cannot write the image (") + std::strerror(errno) + ")");
}

}  // namespace

Image read_image(const std::string& path) {
  if (!std::filesystem::exists(path)) throw file_error(path, "no such file");
  auto input = OIIO::ImageInput::open(path);
  if (!input) {
    throw file_error(path, "cannot read as an image (" + OIIO::geterror() + ")");
  }
  const OIIO::ImageSpec& spec = input->spec();
  check_header_size(spec, path);
  Image image(spec.width, spec.height, spec.nchannels);
  if (!input->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.pixels.data())) {
    throw file_error(path, "cannot decode the image (" + input->geterror() + ")");
  }
  return image;
}

void write_image(StagedOutput& output, const std::string& path, const Image& image) {
  if (image.width <= 0 || image.height <= 0 || image.channels <= 0) {
    throw file_error(path, "refusing to write an empty image");
  }
  auto out = OIIO::ImageOutput::create(path);
  if (!out) throw file_error(path, "unsupported image format '" + lowercase_extension(path) + "'");
  const std::string temporary = output.stage(path);
  const bool is_float_format = lowercase_extension(path) == ".exr";
  OIIO::ImageSpec spec(image.width, image.height, image.channels,
                       is_float_format ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::UINT8);
  if (image.channels == 4 || image.channels == 2) spec.alpha_channel = image.channels - 1;
  // Some of OIIO's writers (PNG among them) report success over a short write, e.g. on a full
  // disk; so the image is encoded in memory where the writer allows and written out here, with
  // every write checked.
  std::vector<unsigned char> encoded;
  OIIO::Filesystem::IOVecOutput memory(encoded);
  const bool in_memory = out->supports("ioproxy");
  if (in_memory) {
    OIIO::Filesystem::IOProxy* proxy = &memory;
    spec.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
  }
  if (!out->open(temporary, spec) ||
      !out->write_image(OIIO::TypeDesc::FLOAT, image.pixels.data()) || !out->close()) {
    throw file_error(
        path, "cannot write the image (" + user_message(out->geterror(), temporary, path) + ")");
  }
  if (in_memory) write_bytes(temporary, encoded, path);
}

void write_image(const std::string& path, const Image& image) {
  StagedOutput output;
  write_image(output, path, image);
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
  return checked_photo_and_mask(photo, photo_path,
                                mask_path ? read_mask(*mask_path) : alpha_mask(photo, photo_path),
                                mask_path ? *mask_path : photo_path);
}

bool has_transparency(const Image& image) {
  const int alpha = alpha_channel_of(image);
  if (alpha < 0) return false;
  for (size_t i = size_t(alpha); i < image.pixels.size(); i += size_t(image.channels)) {
    if (image.pixels[i] < 1.0f) return true;
  }
  return false;
}

PhotoAndMask checked_photo_and_mask(const Image& photo, const std::string& photo_path, Image mask,
                                    const std::string& mask_name) {
  PhotoAndMask result{drop_to_rgb(photo), std::move(mask)};
  if (result.mask.width != photo.width || result.mask.height != photo.height) {
    throw file_error(mask_name, "mask is " + std::to_string(result.mask.width) + "x" +
                                    std::to_string(result.mask.height) + " but the photo " +
                                    photo_path + " is " + std::to_string(photo.width) + "x" +
                                    std::to_string(photo.height));
  }
  const auto foreground = std::count_if(result.mask.pixels.begin(), result.mask.pixels.end(),
                                        [](float m) { return m > kMaskThreshold; });
  if (foreground == 0) throw file_error(mask_name, "mask is empty (no foreground pixel)");
  if (foreground < kMinMaskPixels) {
    throw file_error(mask_name, "mask has only " + std::to_string(foreground) +
                                    " foreground pixels; a silhouette of fewer than " +
                                    std::to_string(kMinMaskPixels) +
                                    " gives no shape to reconstruct");
  }
  return result;
}

}  // namespace meshinv
