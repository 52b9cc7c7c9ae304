#include "core/segment/photo_segmentation.h"

#include <algorithm>
#include <cstdint>
#include <sstream>

#include "core/nn/resize_bilinear.h"
#include "geometry/error.h"

namespace meshinv::segment {
namespace {

// IS-Net's input normalisation as the package's pipeline applies it to 8-bit RGB:
// (v − 128) / 256 (docs/segmentation.md).
constexpr float kInputMean = 128.0f;
constexpr float kInputScale = 1.0f / 256.0f;

std::string percent(double fraction) {
  std::ostringstream text;
  text.precision(fraction < 0.1 ? 2 : 3);
  text << 100.0 * fraction << " %";
  return text.str();
}

// 8-connected components of `foreground` (width × height, row-major): per pixel its component
// (−1 for background), and each component's size. A flood fill with an explicit stack, so that a
// photo-filling object does not overflow the call stack.
std::vector<int64_t> label_components(const std::vector<uint8_t>& foreground, int width, int height,
                                      std::vector<int32_t>& labels) {
  labels.assign(foreground.size(), -1);
  std::vector<int64_t> sizes;
  std::vector<int64_t> stack;
  for (int64_t start = 0; start < int64_t(foreground.size()); ++start) {
    if (!foreground[size_t(start)] || labels[size_t(start)] >= 0) continue;
    const int32_t label = int32_t(sizes.size());
    int64_t size = 0;
    labels[size_t(start)] = label;
    stack.push_back(start);
    while (!stack.empty()) {
      const int64_t p = stack.back();
      stack.pop_back();
      ++size;
      const int x = int(p % width), y = int(p / width);
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
          const int64_t q = int64_t(ny) * width + nx;
          if (foreground[size_t(q)] && labels[size_t(q)] < 0) {
            labels[size_t(q)] = label;
            stack.push_back(q);
          }
        }
      }
    }
    sizes.push_back(size);
  }
  return sizes;
}

// The photo resized (bilinear, half-pixel) to the network's input and normalised, into `input`.
void fill_network_input(const Image& photo, const nn::Shape& shape, nn::Tensor& input) {
  input.resize(shape);
  const nn::BilinearTaps rows = nn::bilinear_taps(photo.height, shape.h);
  const nn::BilinearTaps columns = nn::bilinear_taps(photo.width, shape.w);
  const int channels = photo.channels;
#pragma omp parallel for schedule(static)
  for (int i = 0; i < shape.h; ++i) {
    const float wy = rows.weight[size_t(i)];
    const float* top =
        photo.pixels.data() + size_t(rows.first[size_t(i)]) * photo.width * channels;
    const float* bottom =
        photo.pixels.data() + size_t(rows.second[size_t(i)]) * photo.width * channels;
    for (int j = 0; j < shape.w; ++j) {
      const size_t a = size_t(columns.first[size_t(j)]) * channels,
                   b = size_t(columns.second[size_t(j)]) * channels;
      const float wx = columns.weight[size_t(j)];
      for (int c = 0; c < 3; ++c) {
        const float upper = top[a + c] + wx * (top[b + c] - top[a + c]);
        const float lower = bottom[a + c] + wx * (bottom[b + c] - bottom[a + c]);
        const float value = 255.0f * (upper + wy * (lower - upper));
        input.at(0, c, i, j) = (value - kInputMean) * kInputScale;
      }
    }
  }
}

// The network's map resized back to the photo's size into `probability` (photo.width ×
// photo.height, one channel), `foreground` the pixels above `threshold`; returns the highest
// probability.
float photo_probability(const nn::Tensor& output, const Image& photo, float threshold,
                        Image& probability, std::vector<uint8_t>& foreground) {
  probability = Image(photo.width, photo.height, 1);
  foreground.assign(size_t(photo.width) * photo.height, 0);
  float highest = 0.0f;
  const nn::BilinearTaps rows = nn::bilinear_taps(output.h(), photo.height);
  const nn::BilinearTaps columns = nn::bilinear_taps(output.w(), photo.width);
  const float* map = output.data();
#pragma omp parallel for schedule(static) reduction(max : highest)
  for (int y = 0; y < photo.height; ++y) {
    const float wy = rows.weight[size_t(y)];
    const float* top = map + size_t(rows.first[size_t(y)]) * output.w();
    const float* bottom = map + size_t(rows.second[size_t(y)]) * output.w();
    float* out = probability.pixels.data() + size_t(y) * photo.width;
    uint8_t* inside = foreground.data() + size_t(y) * photo.width;
    for (int x = 0; x < photo.width; ++x) {
      const int a = columns.first[size_t(x)], b = columns.second[size_t(x)];
      const float wx = columns.weight[size_t(x)];
      const float upper = top[a] + wx * (top[b] - top[a]);
      const float lower = bottom[a] + wx * (bottom[b] - bottom[a]);
      out[x] = upper + wy * (lower - upper);
      inside[x] = out[x] > threshold;
      highest = std::max(highest, out[x]);
    }
  }
  return highest;
}

// The warnings of a chosen piece: one that touches most of the photo's border, and other pieces
// nearly as large. Sets result.border_fraction.
void add_mask_warnings(const std::vector<int32_t>& labels, const std::vector<int64_t>& sizes,
                       int32_t chosen, int width, int height, PhotoSegmentation& result) {
  const int64_t largest = sizes[size_t(chosen)];
  int64_t border = 0, border_inside = 0;
  const auto count_border = [&](int x, int y) {
    ++border;
    border_inside += labels[size_t(y) * width + x] == chosen;
  };
  for (int x = 0; x < width; ++x) {
    count_border(x, 0);
    count_border(x, height - 1);
  }
  for (int y = 1; y + 1 < height; ++y) {
    count_border(0, y);
    count_border(width - 1, y);
  }
  result.border_fraction = double(border_inside) / double(border);
  if (result.border_fraction > kBorderWarningFraction) {
    result.warnings.push_back("the mask touches " + percent(result.border_fraction) +
                              " of the photo's border: the object may be cut off by the frame, "
                              "or the background taken for the object");
  }
  std::vector<int64_t> others(sizes);
  others.erase(others.begin() + chosen);
  const int large_pieces = 1 + int(std::count_if(others.begin(), others.end(), [&](int64_t size) {
                             return double(size) >= kSecondPieceWarningRatio * double(largest);
                           }));
  if (large_pieces > 1) {
    const int64_t second = *std::max_element(others.begin(), others.end());
    result.warnings.push_back("the mask splits into " + std::to_string(large_pieces) +
                              " large pieces: the largest (" + percent(result.object_fraction) +
                              " of the photo) is kept, the next is " +
                              percent(double(second) / double(largest)) + " of its size");
  }
}

}  // namespace

PhotoSegmenter::PhotoSegmenter(const std::string& model_path) : net_(model_path) {
  const nn::Shape& input = net_.input_shape();
  if (input.n != 1 || input.c != 3) {
    throw file_error(model_path,
                     "segmenter input " + input.to_string() + " is not one RGB image (1, 3, H, W)");
  }
}

PhotoSegmentation PhotoSegmenter::segment(const Image& photo, const std::string& label,
                                          const SegmentationOptions& options) {
  if (photo.channels < 3) {
    throw file_error(label, "not an RGB photo (" + std::to_string(photo.channels) +
                                " channel(s)): the segmenter needs colour");
  }
  if (photo.width < kMinSegmentationSide || photo.height < kMinSegmentationSide) {
    throw file_error(label, "photo of " + std::to_string(photo.width) + "x" +
                                std::to_string(photo.height) +
                                " pixels is too small to segment: at least " +
                                std::to_string(kMinSegmentationSide) + " pixels a side");
  }
  if (!(options.threshold > 0.0f && options.threshold < 1.0f)) {
    throw Error("segmentation threshold " + std::to_string(options.threshold) +
                " is not in (0, 1)");
  }
  fill_network_input(photo, net_.input_shape(), input_);
  const nn::Tensor& output = net_.forward(input_);

  PhotoSegmentation result;
  std::vector<uint8_t> foreground;
  const float highest =
      photo_probability(output, photo, options.threshold, result.probability, foreground);

  std::vector<int32_t> labels;
  const std::vector<int64_t> sizes =
      label_components(foreground, photo.width, photo.height, labels);
  result.components = int(sizes.size());
  const auto largest = std::max_element(sizes.begin(), sizes.end());
  if (largest == sizes.end() || *largest < kMinObjectPixels) {
    std::ostringstream highest_text;
    highest_text.precision(3);
    highest_text << highest;
    throw file_error(
        label, "no object found: " + std::to_string(largest == sizes.end() ? 0 : *largest) +
                   " pixels above the threshold " + std::to_string(options.threshold) +
                   " in the largest piece (at least " + std::to_string(kMinObjectPixels) +
                   " needed; the highest probability is " + highest_text.str() + "): give a mask");
  }
  const int32_t chosen = int32_t(largest - sizes.begin());
  result.mask = Image(photo.width, photo.height, 1);
  for (size_t p = 0; p < labels.size(); ++p) result.mask.pixels[p] = labels[p] == chosen;
  result.object_fraction = double(*largest) / double(labels.size());

  add_mask_warnings(labels, sizes, chosen, photo.width, photo.height, result);
  return result;
}

}  // namespace meshinv::segment
