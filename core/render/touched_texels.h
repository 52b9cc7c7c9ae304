#pragma once
// Which texels of a gradient map the renderer's backward wrote, as one column interval per texel
// row: the next backward zeroes only those, and per-thread buffers are summed only there. (A
// 512² RGB gradient is 3 MB; a view of the template touches about half of it.)
#include <algorithm>
#include <vector>

#include "geometry/bilinear.h"
#include "geometry/planar_map.h"

namespace meshinv::render {

class TouchedTexels {
 public:
  // Forgets everything: `height` rows, none touched.
  void reset(int height) {
    first_.assign(size_t(height), kNone);
    last_.assign(size_t(height), -1);
  }
  void add(const BilinearTap& tap) {
    const int lo = std::min(tap.x0, tap.x1), hi = std::max(tap.x0, tap.x1);
    for (const int y : {tap.y0, tap.y1}) {
      first_[size_t(y)] = std::min(first_[size_t(y)], lo);
      last_[size_t(y)] = std::max(last_[size_t(y)], hi);
    }
  }
  // Adds the texels `other` touched (both sized for the same map).
  void merge(const TouchedTexels& other) {
    for (size_t y = 0; y < first_.size(); ++y) {
      first_[y] = std::min(first_[y], other.first_[y]);
      last_[y] = std::max(last_[y], other.last_[y]);
    }
  }
  // Sets the touched texels of every channel of `map` to 0.
  void zero(PlanarMap& map) const {
    for_each_run(map, [](float* run, const float*, int n) { std::fill_n(run, n, 0.0f); });
  }
  // target += source over the touched texels.
  void add_to(const PlanarMap& source, PlanarMap& target) const {
    for_each_run(target, [&](float* run, const float* offset_base, int n) {
      const float* from = source.values.data() + (run - offset_base);
      for (int i = 0; i < n; ++i) run[i] += from[i];
    });
  }

 private:
  static constexpr int kNone = 1 << 30;

  // f(run start in map, map start, run length) for each channel's touched run of each row.
  template <typename F>
  void for_each_run(PlanarMap& map, F f) const {
    const int rows = std::min(int(first_.size()), map.height);
    for (int c = 0; c < map.channels; ++c) {
      for (int y = 0; y < rows; ++y) {
        if (first_[size_t(y)] > last_[size_t(y)]) continue;
        f(&map.at(c, y, first_[size_t(y)]), map.values.data(),
          last_[size_t(y)] - first_[size_t(y)] + 1);
      }
    }
  }

  std::vector<int> first_, last_;
};

}  // namespace meshinv::render
