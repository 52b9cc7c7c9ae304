#include "core/train/spectral_norm_binding.h"

#include <algorithm>
#include <string>

namespace meshinv::train {
namespace {

std::string layer_name(const nn::Conv2d& conv) {
  const std::string& name = conv.weight.name;  // "<layer>.weight"
  return name.substr(0, name.size() - std::string(".weight").size());
}

void fill_unit_normal(nn::Tensor& vector, std::mt19937& rng) {
  std::normal_distribution<float> normal;
  for (float& x : vector.flat()) x = normal(rng);
  vector.flat() /= std::max(vector.flat().norm(), nn::kSpectralNormEpsilon);
}

}  // namespace

SpectralNormBinding::SpectralNormBinding(nn::Conv2d& conv, std::mt19937& rng)
    : conv_(conv), norm_(layer_name(conv), conv.weight.value.shape()) {
  norm_.weight_orig.value = conv.weight.value;
  fill_unit_normal(norm_.u, rng);
  fill_unit_normal(norm_.v, rng);
}

void SpectralNormBinding::prepare(bool training) { norm_.normalize(conv_.weight.value, training); }

void SpectralNormBinding::collect_gradient() {
  norm_.backward(conv_.weight.gradient);
  conv_.weight.gradient.set_zero();
}

void SpectralNormBinding::append_state(std::vector<nn::StateEntry>& entries) {
  const nn::Shape s = norm_.weight_orig.value.shape();
  entries.push_back({norm_.weight_orig.name, &norm_.weight_orig.value, {s.n, s.c, s.h, s.w}});
  entries.push_back({norm_.u_name, &norm_.u, {norm_.u.size()}});
  entries.push_back({norm_.v_name, &norm_.v, {norm_.v.size()}});
}

}  // namespace meshinv::train
