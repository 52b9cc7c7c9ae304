#include "core/evaluation/inception_features.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/nn/conv2d.h"
#include "core/nn/pooling.h"
#include "core/nn/safetensors.h"
#include "core/nn/state_dict.h"
#include "geometry/error.h"

namespace meshinv::evaluation {

namespace {

using nn::Tensor;

// torchvision's BasicConv2d with its batch norm folded in: convolution with bias, then ReLU.
class BasicConv {
 public:
  BasicConv(std::string name, int in, int out, int kernel_h, int kernel_w, int stride = 1,
            int pad_h = 0, int pad_w = 0)
      : name_(std::move(name)),
        conv_(name_ + ".conv", in, out, options(kernel_h, kernel_w, stride, pad_h, pad_w)) {}

  // The state-dict entries of the unfolded layer (conv weight, the batch norm's four tensors).
  void add_entries(std::vector<nn::StateEntry>& entries) {
    const int64_t out = conv_.out_channels();
    const nn::Conv2dOptions& o = conv_.options();
    entries.push_back({name_ + ".conv.weight",
                       &conv_.weight.value,
                       {out, conv_.in_channels(), o.kernel_h, o.kernel_w}});
    Tensor* norm[] = {&gamma_, &beta_, &mean_, &variance_};
    const char* suffix[] = {".bn.weight", ".bn.bias", ".bn.running_mean", ".bn.running_var"};
    for (int k = 0; k < 4; ++k) {
      norm[k]->resize(int(out), 1);
      entries.push_back({name_ + suffix[k], norm[k], {out}});
    }
  }

  // W' = W·γ/√(σ² + ε), b' = β − μ·γ/√(σ² + ε), in double; frees the batch-norm tensors.
  void fold_batch_norm(const std::string& path) {
    const Eigen::Index per_output = conv_.weight.value.size() / conv_.out_channels();
    for (int o = 0; o < conv_.out_channels(); ++o) {
      const double variance = variance_.data()[o];
      if (variance + kInceptionBatchNormEpsilon <= 0) {
        throw file_error(
            path, name_ + ".bn.running_var holds a value ≤ −ε (" + std::to_string(variance) + ")");
      }
      const double scale = gamma_.data()[o] / std::sqrt(variance + kInceptionBatchNormEpsilon);
      float* w = conv_.weight.value.data() + o * per_output;
      for (Eigen::Index k = 0; k < per_output; ++k) w[k] = float(double(w[k]) * scale);
      conv_.bias.value.data()[o] = float(double(beta_.data()[o]) - mean_.data()[o] * scale);
    }
    gamma_ = beta_ = mean_ = variance_ = Tensor();
  }

  const Tensor& forward(const Tensor& x) {
    conv_.forward(x, y_);
    y_.flat() = y_.flat().cwiseMax(0.0f);
    return y_;
  }

 private:
  static nn::Conv2dOptions options(int kernel_h, int kernel_w, int stride, int pad_h, int pad_w) {
    nn::Conv2dOptions o;
    o.kernel_h = kernel_h;
    o.kernel_w = kernel_w;
    o.stride_h = o.stride_w = stride;
    o.pad_h = pad_h;
    o.pad_w = pad_w;
    return o;
  }

  std::string name_;
  nn::Conv2d conv_;
  Tensor gamma_, beta_, mean_, variance_;
  Tensor y_;
};

// Concatenates the parts along channels (same N, H, W) into y.
void concatenate(const std::vector<const Tensor*>& parts, Tensor& y) {
  int channels = 0;
  for (const Tensor* p : parts) channels += p->c();
  const Tensor& first = *parts.front();
  y.resize(first.n(), channels, first.h(), first.w());
  for (int b = 0; b < first.n(); ++b) {
    float* out = y.sample(b);
    for (const Tensor* p : parts) {
      std::copy(p->sample(b), p->sample(b) + p->sample_size(), out);
      out += p->sample_size();
    }
  }
}

// Each block below is torchvision's Inception3 block of the same name (models/inception.py):
// the same sub-layer names, kernels, paddings and concatenation order.
class InceptionA {
 public:
  InceptionA(const std::string& n, int in, int pool_features)
      : b1x1_(n + ".branch1x1", in, 64, 1, 1),
        b5x5_1_(n + ".branch5x5_1", in, 48, 1, 1),
        b5x5_2_(n + ".branch5x5_2", 48, 64, 5, 5, 1, 2, 2),
        b3x3dbl_1_(n + ".branch3x3dbl_1", in, 64, 1, 1),
        b3x3dbl_2_(n + ".branch3x3dbl_2", 64, 96, 3, 3, 1, 1, 1),
        b3x3dbl_3_(n + ".branch3x3dbl_3", 96, 96, 3, 3, 1, 1, 1),
        pool_(n + ".branch_pool", in, pool_features, 1, 1) {}
  std::vector<BasicConv*> layers() {
    return {&b1x1_, &b5x5_1_, &b5x5_2_, &b3x3dbl_1_, &b3x3dbl_2_, &b3x3dbl_3_, &pool_};
  }
  void forward(const Tensor& x, Tensor& y) {
    const Tensor& a = b1x1_.forward(x);
    const Tensor& b = b5x5_2_.forward(b5x5_1_.forward(x));
    const Tensor& c = b3x3dbl_3_.forward(b3x3dbl_2_.forward(b3x3dbl_1_.forward(x)));
    nn::padded_average_pool(x, 3, 1, 1, pooled_);
    concatenate({&a, &b, &c, &pool_.forward(pooled_)}, y);
  }

 private:
  BasicConv b1x1_, b5x5_1_, b5x5_2_, b3x3dbl_1_, b3x3dbl_2_, b3x3dbl_3_, pool_;
  Tensor pooled_;
};

class InceptionB {
 public:
  InceptionB(const std::string& n, int in)
      : b3x3_(n + ".branch3x3", in, 384, 3, 3, 2),
        b3x3dbl_1_(n + ".branch3x3dbl_1", in, 64, 1, 1),
        b3x3dbl_2_(n + ".branch3x3dbl_2", 64, 96, 3, 3, 1, 1, 1),
        b3x3dbl_3_(n + ".branch3x3dbl_3", 96, 96, 3, 3, 2) {}
  std::vector<BasicConv*> layers() { return {&b3x3_, &b3x3dbl_1_, &b3x3dbl_2_, &b3x3dbl_3_}; }
  void forward(const Tensor& x, Tensor& y) {
    const Tensor& a = b3x3_.forward(x);
    const Tensor& b = b3x3dbl_3_.forward(b3x3dbl_2_.forward(b3x3dbl_1_.forward(x)));
    nn::max_pool(x, 3, 2, pooled_);
    concatenate({&a, &b, &pooled_}, y);
  }

 private:
  BasicConv b3x3_, b3x3dbl_1_, b3x3dbl_2_, b3x3dbl_3_;
  Tensor pooled_;
};

class InceptionC {
 public:
  InceptionC(const std::string& n, int in, int c7)
      : b1x1_(n + ".branch1x1", in, 192, 1, 1),
        b7x7_1_(n + ".branch7x7_1", in, c7, 1, 1),
        b7x7_2_(n + ".branch7x7_2", c7, c7, 1, 7, 1, 0, 3),
        b7x7_3_(n + ".branch7x7_3", c7, 192, 7, 1, 1, 3, 0),
        b7x7dbl_1_(n + ".branch7x7dbl_1", in, c7, 1, 1),
        b7x7dbl_2_(n + ".branch7x7dbl_2", c7, c7, 7, 1, 1, 3, 0),
        b7x7dbl_3_(n + ".branch7x7dbl_3", c7, c7, 1, 7, 1, 0, 3),
        b7x7dbl_4_(n + ".branch7x7dbl_4", c7, c7, 7, 1, 1, 3, 0),
        b7x7dbl_5_(n + ".branch7x7dbl_5", c7, 192, 1, 7, 1, 0, 3),
        pool_(n + ".branch_pool", in, 192, 1, 1) {}
  std::vector<BasicConv*> layers() {
    return {&b1x1_,      &b7x7_1_,    &b7x7_2_,    &b7x7_3_,    &b7x7dbl_1_,
            &b7x7dbl_2_, &b7x7dbl_3_, &b7x7dbl_4_, &b7x7dbl_5_, &pool_};
  }
  void forward(const Tensor& x, Tensor& y) {
    const Tensor& a = b1x1_.forward(x);
    const Tensor& b = b7x7_3_.forward(b7x7_2_.forward(b7x7_1_.forward(x)));
    const Tensor& c = b7x7dbl_5_.forward(
        b7x7dbl_4_.forward(b7x7dbl_3_.forward(b7x7dbl_2_.forward(b7x7dbl_1_.forward(x)))));
    nn::padded_average_pool(x, 3, 1, 1, pooled_);
    concatenate({&a, &b, &c, &pool_.forward(pooled_)}, y);
  }

 private:
  BasicConv b1x1_, b7x7_1_, b7x7_2_, b7x7_3_, b7x7dbl_1_, b7x7dbl_2_, b7x7dbl_3_, b7x7dbl_4_,
      b7x7dbl_5_, pool_;
  Tensor pooled_;
};

class InceptionD {
 public:
  InceptionD(const std::string& n, int in)
      : b3x3_1_(n + ".branch3x3_1", in, 192, 1, 1),
        b3x3_2_(n + ".branch3x3_2", 192, 320, 3, 3, 2),
        b7x7x3_1_(n + ".branch7x7x3_1", in, 192, 1, 1),
        b7x7x3_2_(n + ".branch7x7x3_2", 192, 192, 1, 7, 1, 0, 3),
        b7x7x3_3_(n + ".branch7x7x3_3", 192, 192, 7, 1, 1, 3, 0),
        b7x7x3_4_(n + ".branch7x7x3_4", 192, 192, 3, 3, 2) {}
  std::vector<BasicConv*> layers() {
    return {&b3x3_1_, &b3x3_2_, &b7x7x3_1_, &b7x7x3_2_, &b7x7x3_3_, &b7x7x3_4_};
  }
  void forward(const Tensor& x, Tensor& y) {
    const Tensor& a = b3x3_2_.forward(b3x3_1_.forward(x));
    const Tensor& b = b7x7x3_4_.forward(b7x7x3_3_.forward(b7x7x3_2_.forward(b7x7x3_1_.forward(x))));
    nn::max_pool(x, 3, 2, pooled_);
    concatenate({&a, &b, &pooled_}, y);
  }

 private:
  BasicConv b3x3_1_, b3x3_2_, b7x7x3_1_, b7x7x3_2_, b7x7x3_3_, b7x7x3_4_;
  Tensor pooled_;
};

class InceptionE {
 public:
  InceptionE(const std::string& n, int in)
      : b1x1_(n + ".branch1x1", in, 320, 1, 1),
        b3x3_1_(n + ".branch3x3_1", in, 384, 1, 1),
        b3x3_2a_(n + ".branch3x3_2a", 384, 384, 1, 3, 1, 0, 1),
        b3x3_2b_(n + ".branch3x3_2b", 384, 384, 3, 1, 1, 1, 0),
        b3x3dbl_1_(n + ".branch3x3dbl_1", in, 448, 1, 1),
        b3x3dbl_2_(n + ".branch3x3dbl_2", 448, 384, 3, 3, 1, 1, 1),
        b3x3dbl_3a_(n + ".branch3x3dbl_3a", 384, 384, 1, 3, 1, 0, 1),
        b3x3dbl_3b_(n + ".branch3x3dbl_3b", 384, 384, 3, 1, 1, 1, 0),
        pool_(n + ".branch_pool", in, 192, 1, 1) {}
  std::vector<BasicConv*> layers() {
    return {&b1x1_,      &b3x3_1_,     &b3x3_2a_,    &b3x3_2b_, &b3x3dbl_1_,
            &b3x3dbl_2_, &b3x3dbl_3a_, &b3x3dbl_3b_, &pool_};
  }
  void forward(const Tensor& x, Tensor& y) {
    const Tensor& a = b1x1_.forward(x);
    const Tensor& s = b3x3_1_.forward(x);
    const Tensor& b1 = b3x3_2a_.forward(s);
    const Tensor& b2 = b3x3_2b_.forward(s);
    const Tensor& d = b3x3dbl_2_.forward(b3x3dbl_1_.forward(x));
    const Tensor& c1 = b3x3dbl_3a_.forward(d);
    const Tensor& c2 = b3x3dbl_3b_.forward(d);
    nn::padded_average_pool(x, 3, 1, 1, pooled_);
    concatenate({&a, &b1, &b2, &c1, &c2, &pool_.forward(pooled_)}, y);
  }

 private:
  BasicConv b1x1_, b3x3_1_, b3x3_2a_, b3x3_2b_, b3x3dbl_1_, b3x3dbl_2_, b3x3dbl_3a_, b3x3dbl_3b_,
      pool_;
  Tensor pooled_;
};

}  // namespace

struct InceptionFeatures::Network {
  BasicConv conv1a{"Conv2d_1a_3x3", 3, 32, 3, 3, 2};
  BasicConv conv2a{"Conv2d_2a_3x3", 32, 32, 3, 3};
  BasicConv conv2b{"Conv2d_2b_3x3", 32, 64, 3, 3, 1, 1, 1};
  BasicConv conv3b{"Conv2d_3b_1x1", 64, 80, 1, 1};
  BasicConv conv4a{"Conv2d_4a_3x3", 80, 192, 3, 3};
  InceptionA mixed5b{"Mixed_5b", 192, 32}, mixed5c{"Mixed_5c", 256, 64},
      mixed5d{"Mixed_5d", 288, 64};
  InceptionB mixed6a{"Mixed_6a", 288};
  InceptionC mixed6b{"Mixed_6b", 768, 128}, mixed6c{"Mixed_6c", 768, 160},
      mixed6d{"Mixed_6d", 768, 160}, mixed6e{"Mixed_6e", 768, 192};
  InceptionD mixed7a{"Mixed_7a", 768};
  InceptionE mixed7b{"Mixed_7b", 1280}, mixed7c{"Mixed_7c", 2048};
  Tensor input, pooled, a, b;

  std::vector<BasicConv*> layers() {
    std::vector<BasicConv*> all = {&conv1a, &conv2a, &conv2b, &conv3b, &conv4a};
    const auto add = [&](std::vector<BasicConv*> more) {
      all.insert(all.end(), more.begin(), more.end());
    };
    for (InceptionA* m : {&mixed5b, &mixed5c, &mixed5d}) add(m->layers());
    add(mixed6a.layers());
    for (InceptionC* m : {&mixed6b, &mixed6c, &mixed6d, &mixed6e}) add(m->layers());
    add(mixed7a.layers());
    for (InceptionE* m : {&mixed7b, &mixed7c}) add(m->layers());
    return all;
  }

  // input (N × 3 × S × S) → the N × 2048 × h × w output of Mixed_7c in `a`.
  const Tensor& forward() {
    const Tensor& c2b = conv2b.forward(conv2a.forward(conv1a.forward(input)));
    nn::max_pool(c2b, 3, 2, pooled);
    const Tensor& c4a = conv4a.forward(conv3b.forward(pooled));
    nn::max_pool(c4a, 3, 2, a);
    mixed5b.forward(a, b);
    mixed5c.forward(b, a);
    mixed5d.forward(a, b);
    mixed6a.forward(b, a);
    mixed6b.forward(a, b);
    mixed6c.forward(b, a);
    mixed6d.forward(a, b);
    mixed6e.forward(b, a);
    mixed7a.forward(a, b);
    mixed7b.forward(b, a);
    mixed7c.forward(a, b);
    std::swap(a, b);
    return a;
  }
};

InceptionFeatures::InceptionFeatures(const std::string& path, int input_size)
    : network_(std::make_unique<Network>()), input_size_(input_size) {
  if (input_size < kInceptionMinimumInputSize) {
    throw Error("Inception features: input size " + std::to_string(input_size) +
                " is below the network's minimum " + std::to_string(kInceptionMinimumInputSize));
  }
  nn::SafetensorsReader reader(path);
  const auto architecture = reader.metadata().find("architecture");
  const std::string found =
      architecture == reader.metadata().end() ? "none" : "'" + architecture->second + "'";
  if (found != std::string("'") + kInceptionArchitecture + "'") {
    throw file_error(path, "not an Inception-v3 feature model (architecture " + found +
                               ", expected '" + kInceptionArchitecture +
                               "'; convert torchvision's state dict with "
                               "tools/convert_inception.py)");
  }
  std::vector<nn::StateEntry> entries;
  const std::vector<BasicConv*> layers = network_->layers();
  for (BasicConv* layer : layers) layer->add_entries(entries);
  read_state(reader, entries);
  for (BasicConv* layer : layers) layer->fold_batch_norm(path);
}

InceptionFeatures::~InceptionFeatures() = default;
InceptionFeatures::InceptionFeatures(InceptionFeatures&&) noexcept = default;
InceptionFeatures& InceptionFeatures::operator=(InceptionFeatures&&) noexcept = default;

void inception_input(const Image& image, int size, float* planes) {
  if (image.channels < 3 || image.width < 1 || image.height < 1) {
    throw Error("Inception features: an image of " + std::to_string(image.width) + "x" +
                std::to_string(image.height) + "x" + std::to_string(image.channels) +
                " (RGB expected)");
  }
  // Per output index: the two source indices and the weight of the second.
  struct Tap {
    int first, second;
    float weight;
  };
  const auto taps = [size](int source_size) {
    std::vector<Tap> result(static_cast<size_t>(size));
    const double scale = double(source_size) / size;
    for (int d = 0; d < size; ++d) {
      const double source = std::max((d + 0.5) * scale - 0.5, 0.0);
      const int first = std::min(int(source), source_size - 1);
      const int second = std::min(first + 1, source_size - 1);
      result[size_t(d)] = {first, second, float(source - first)};
    }
    return result;
  };
  const std::vector<Tap> rows = taps(image.height), columns = taps(image.width);
  for (int c = 0; c < 3; ++c) {
    float* plane = planes + size_t(c) * size * size;
    for (int y = 0; y < size; ++y) {
      const Tap& r = rows[size_t(y)];
      for (int x = 0; x < size; ++x) {
        const Tap& k = columns[size_t(x)];
        const float top = image.at(k.first, r.first, c) * (1 - k.weight) +
                          image.at(k.second, r.first, c) * k.weight;
        const float bottom = image.at(k.first, r.second, c) * (1 - k.weight) +
                             image.at(k.second, r.second, c) * k.weight;
        plane[y * size + x] = 2.0f * (top * (1 - r.weight) + bottom * r.weight) - 1.0f;
      }
    }
  }
}

Eigen::MatrixXf InceptionFeatures::features(const std::vector<Image>& images, int batch) {
  if (batch < 1) throw Error("Inception features: batch must be ≥ 1");
  Eigen::MatrixXf result(Eigen::Index(images.size()), kInceptionFeatureSize);
  for (size_t first = 0; first < images.size(); first += size_t(batch)) {
    const int count = int(std::min(images.size() - first, size_t(batch)));
    network_->input.resize(count, 3, input_size_, input_size_);
    for (int b = 0; b < count; ++b) {
      inception_input(images[first + size_t(b)], input_size_, network_->input.sample(b));
    }
    const Tensor& top = network_->forward();
    for (int b = 0; b < count; ++b) {
      for (int c = 0; c < kInceptionFeatureSize; ++c) {
        const float* plane = top.plane(b, c);
        double sum = 0;
        for (Eigen::Index k = 0; k < top.plane_size(); ++k) sum += plane[k];
        result(Eigen::Index(first) + b, c) = float(sum / double(top.plane_size()));
      }
    }
  }
  return result;
}

}  // namespace meshinv::evaluation
