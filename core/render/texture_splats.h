#pragma once
// The texture half of the renderer's hard backward: every covered pixel adds its image gradient g
// (one value per channel), bilinearly weighted, to the four texels of its forward lookup
// (the adjoint of sample_bilinear, method-reference §1.6).
//
// Added in pixel order, each pixel hit six scattered cache lines of the C × H × W gradient map
// (two texel rows × three channel planes; at 512² the 3 MB map does not stay in L2) and the touched
// texels had been zeroed in a separate pass beforehand. Here the pixels are counting-sorted by the
// top texel row of their tap and the adds walk the map one texel row at a time: each row is zeroed
// right before its adds, and the rows being added to (a few KB per channel) stay in L1.
//
// Use, with `threads` threads (phases separated by barriers; the renderer counts in its forward
// pass and does the rest in its backward):
//   start (one thread) → count (every thread, its pixels) → place (one thread) →
//   record (every thread, the same pixels in the same order) → prepare_gradient (one thread) →
//   accumulate (every thread) → add_borders (one thread).
// A record is only the caller's index of the pixel: accumulate gathers its tap and gradient from
// the caller's arrays in texel-row order, bucket by bucket (the loads of a bucket are
// independent and overlap; scattered 36-byte record stores did not).
// The sum for each texel is formed in the same order for any thread count, except at the texel
// rows where the threads' row ranges meet (the rows above's pixels are added last there).
// Texels outside what the last two backwards touched are never written: the map must hold zeros
// there, which prepare_gradient() guarantees when it (re)allocates it.
#include <algorithm>
#include <vector>

#include "core/render/compact_tap.h"
#include "geometry/planar_map.h"

namespace meshinv::render {

class TextureSplats {
 public:
  // Forgets the previous pixels; counts for a map of `height` texel rows and `threads` threads.
  void start(int height, int threads);
  int threads() const { return threads_; }
  // Counts one covered pixel whose forward tap's top texel row is `y0` for `thread`.
  void count(int thread, int y0) { ++counts_[size_t(thread)][size_t(y0)]; }
  // Lays out the sorted pixel list and splits the texel rows among the threads.
  void place();
  // Stores the caller's index `slot` of a pixel counted by `thread` with the same row. Each thread
  // records its pixels in the order it counted them.
  void record(int thread, int y0, int slot) {
    slots_[size_t(cursor_[size_t(thread)][size_t(y0)]++)] = slot;
  }
  // Makes `gradient` a `channels` × height × `width` map for accumulate (zeros when its shape
  // changes: the rows that accumulate does not touch must be zero).
  void prepare_gradient(PlanarMap& gradient, int channels, int width);
  // Zeroes and accumulates the texel rows of `thread` into `gradient`, for the recorded slots i
  // with taps `taps[i]` and image gradients `gradients[pixels[i] · channels + c]`; the adds to the
  // first row of the next thread's range wait in a border row.
  void accumulate(int thread, const CompactTap* taps, const int* pixels, const float* gradients,
                  PlanarMap& gradient);
  // Adds the threads' border rows into `gradient`.
  void add_borders(PlanarMap& gradient);

 private:
  struct Interval {
    int first = 1 << 30, last = -1;  // texel columns, inclusive; empty when first > last
    bool empty() const { return first > last; }
    void add(const Interval& other) {
      first = std::min(first, other.first);
      last = std::max(last, other.last);
    }
  };
  // What one thread adds to the first texel row of the next thread's range.
  struct Border {
    int row = -1;  // texel row the border belongs to, or −1
    Interval columns;
    std::vector<float> values;  // channels × width
  };

  int channels_ = 0, height_ = 0, width_ = 0, threads_ = 0;
  std::vector<std::vector<int>> counts_;  // per thread, per texel row: its pixels' count
  std::vector<std::vector<int>> cursor_;  // per thread, per texel row: next record slot
  std::vector<int> bucket_begin_;         // per texel row y0 (+1): its records' first slot
  std::vector<int> thread_rows_;          // per thread (+1): first texel row it owns
  std::vector<int> slots_;                // the recorded slots, sorted by their tap's top row
  std::vector<Interval> written_;         // per texel row: columns the last backward wrote
  std::vector<Border> borders_;           // per thread
};

}  // namespace meshinv::render
