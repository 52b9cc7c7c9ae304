#include "core/loss/vgg_features.h"

#include <algorithm>

#include "core/nn/activations.h"
#include "core/nn/safetensors.h"
#include "core/nn/state_dict.h"
#include "geometry/error.h"

namespace meshinv::loss {

namespace {

struct ConvLayer {
  int index, in, out;  // torchvision's features.<index>
};
constexpr std::array<ConvLayer, 5> kLayers = {
    {{0, 3, 64}, {2, 64, 64}, {5, 64, 128}, {7, 128, 128}, {10, 128, 256}}};

nn::Conv2dOptions same_3x3() {
  nn::Conv2dOptions o;
  o.pad_h = o.pad_w = 1;
  return o;
}

nn::Conv2d make_conv(int k) {
  return nn::Conv2d("features." + std::to_string(kLayers[size_t(k)].index), kLayers[size_t(k)].in,
                    kLayers[size_t(k)].out, same_3x3());
}

}  // namespace

VggFeatures::VggFeatures()
    : conv_{make_conv(0), make_conv(1), make_conv(2), make_conv(3), make_conv(4)} {}

VggFeatures::VggFeatures(const std::string& path) : VggFeatures() {
  nn::SafetensorsReader reader(path);
  if (reader.metadata_value("architecture") != kVggArchitecture) {
    throw file_error(path, "not a VGG-19 feature model (architecture '" +
                               reader.metadata_value("architecture") + "', expected '" +
                               kVggArchitecture + "')");
  }
  std::vector<nn::StateEntry> entries;
  for (size_t k = 0; k < conv_.size(); ++k) {
    const std::string prefix = "features." + std::to_string(kLayers[k].index);
    const int64_t in = kLayers[k].in, out = kLayers[k].out;
    entries.push_back({prefix + ".weight", &conv_[k].weight.value, {out, in, 3, 3}});
    entries.push_back({prefix + ".bias", &conv_[k].bias.value, {out}});
  }
  read_state(reader, entries);
}

const PlanarMap& VggFeatures::forward(const Image& image, const Image& mask) {
  if (image.channels != 3 || mask.channels < 1 || mask.width != image.width ||
      mask.height != image.height || image.width < 4 || image.height < 4) {
    throw Error("VGG features: the image (" + std::to_string(image.width) + "x" +
                std::to_string(image.height) + "x" + std::to_string(image.channels) +
                ") and the mask (" + std::to_string(mask.width) + "x" +
                std::to_string(mask.height) + ") must be the same size, RGB, at least 4x4");
  }
  const int w = image.width, h = image.height;
  mask_ = mask;
  input_.resize(1, 3, h, w);
  for (int c = 0; c < 3; ++c) {
    float* plane = input_.plane(0, c);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const float unit = image.at(x, y, c) / 2.0f + 0.5f;
        plane[y * w + x] =
            (unit - kImageNetMean[size_t(c)]) / kImageNetStd[size_t(c)] * mask.at(x, y, 0);
      }
    }
  }
  auto conv_relu = [&](int k, const nn::Tensor& x) {
    conv_[size_t(k)].forward(x, pre_[size_t(k)]);
    nn::relu(pre_[size_t(k)], post_[size_t(k)]);
  };
  conv_relu(0, input_);
  conv_relu(1, post_[0]);
  pool1_.forward(post_[1], pooled1_);
  conv_relu(2, pooled1_);
  conv_relu(3, post_[2]);
  pool2_.forward(post_[3], pooled2_);
  conv_relu(4, pooled2_);
  const nn::Tensor& out = post_[4];
  features_ = PlanarMap(out.c(), out.h(), out.w());
  std::copy_n(out.data(), out.size(), features_.values.data());
  return features_;
}

const Image& VggFeatures::backward(const PlanarMap& feature_gradient) {
  if (!feature_gradient.same_shape(features_)) {
    throw Error("VGG features: the feature gradient is " +
                std::to_string(feature_gradient.channels) + "x" +
                std::to_string(feature_gradient.height) + "x" +
                std::to_string(feature_gradient.width) + ", not the shape of the last forward");
  }
  nn::Tensor& a = gradient_a_;
  nn::Tensor& b = gradient_b_;
  a.resize(post_[4].shape());
  std::copy_n(feature_gradient.values.data(), a.size(), a.data());
  // Each step: through the ReLU (in place), then the convolution into the other buffer.
  auto relu_conv_backward = [&](int k, nn::Tensor& dy, nn::Tensor& dx) {
    nn::relu_backward(pre_[size_t(k)], dy, dy);
    conv_[size_t(k)].backward(dy, &dx, false);
  };
  relu_conv_backward(4, a, b);  // b: d pooled2
  pool2_.backward(b, a);        // a: d post3
  relu_conv_backward(3, a, b);
  relu_conv_backward(2, b, a);  // a: d pooled1
  pool1_.backward(a, b);        // b: d post1
  relu_conv_backward(1, b, a);
  relu_conv_backward(0, a, b);  // b: d input
  const int w = input_.w(), h = input_.h();
  image_gradient_ = Image(w, h, 3);
  for (int c = 0; c < 3; ++c) {
    const float* plane = b.plane(0, c);
    // x = (I/2 + 1/2 − mean)/std · M: dx/dI = M / (2 std).
    const float scale = 0.5f / kImageNetStd[size_t(c)];
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        image_gradient_.at(x, y, c) = plane[y * w + x] * scale * mask_.at(x, y, 0);
      }
    }
  }
  return image_gradient_;
}

}  // namespace meshinv::loss
