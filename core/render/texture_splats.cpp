#include "core/render/texture_splats.h"

#include <algorithm>

namespace meshinv::render {
namespace {
// Records ahead at which accumulate's first pass over a bucket prefetches.
constexpr int kPrefetchDistance = 8;
constexpr int kFloatsPerLine = 64 / sizeof(float);
}  // namespace

void TextureSplats::start(int height, int threads) {
  height_ = height, threads_ = threads;
  counts_.resize(size_t(threads));
  cursor_.resize(size_t(threads));
  for (std::vector<int>& counts : counts_) counts.assign(size_t(height), 0);
  borders_.resize(size_t(threads));
}

void TextureSplats::prepare_gradient(PlanarMap& gradient, int channels, int width) {
  if (gradient.channels != channels || gradient.height != height_ || gradient.width != width ||
      written_.size() != size_t(height_)) {
    gradient = PlanarMap(channels, height_, width);
    written_.assign(size_t(height_), Interval());
  }
  channels_ = channels, width_ = width;
}

void TextureSplats::place() {
  bucket_begin_.assign(size_t(height_) + 1, 0);
  int slot = 0;
  for (std::vector<int>& cursor : cursor_) cursor.resize(size_t(height_));
  for (int y = 0; y < height_; ++y) {
    bucket_begin_[size_t(y)] = slot;
    for (int t = 0; t < threads_; ++t) {
      cursor_[size_t(t)][size_t(y)] = slot;
      slot += counts_[size_t(t)][size_t(y)];
    }
  }
  bucket_begin_[size_t(height_)] = slot;
  slots_.resize(size_t(slot));
  // Rows split so that each thread gets about as many records.
  thread_rows_.assign(size_t(threads_) + 1, height_);
  thread_rows_[0] = 0;
  int y = 0;
  for (int t = 1; t < threads_; ++t) {
    const long long target = (long long)slot * t / threads_;
    while (y < height_ && bucket_begin_[size_t(y)] < target) ++y;
    thread_rows_[size_t(t)] = y;
  }
}

void TextureSplats::accumulate(int thread, const CompactTap* taps, const int* pixels,
                               const float* gradients, PlanarMap& gradient) {
  const int begin = thread_rows_[size_t(thread)], end = thread_rows_[size_t(thread) + 1];
  Border& border = borders_[size_t(thread)];
  border.row = -1;
  if (begin >= end) return;
  const auto columns_of = [&](int y) {
    Interval columns;
    const int bucket_end = bucket_begin_[size_t(y) + 1];
    for (int i = bucket_begin_[size_t(y)]; i < bucket_end; ++i) {
      // The first touch of the bucket's taps and image gradients (the channel loops find them in
      // L1 a row later): their addresses are known well ahead, their loads mostly miss.
      if (i + kPrefetchDistance < bucket_end) {
        const int ahead = slots_[size_t(i + kPrefetchDistance)];
        __builtin_prefetch(&taps[ahead]);
        __builtin_prefetch(&gradients[size_t(pixels[ahead]) * size_t(channels_)]);
      }
      const CompactTap& t = taps[slots_[size_t(i)]];
      columns.add({std::min(t.x0, t.x1), std::max(t.x0, t.x1)});  // wrap: x1 = 0, x0 = W − 1
    }
    return columns;
  };
  // Row y receives the adds of bucket y (top rows) and of bucket y − 1 (bottom rows); it is
  // zeroed where this backward or the last one writes it, just before bucket y − 1's adds.
  const auto zero_row = [&](int y, const Interval& bucket, const Interval& bucket_above) {
    Interval now = bucket;
    now.add(bucket_above);
    Interval zero = now;
    zero.add(written_[size_t(y)]);
    written_[size_t(y)] = now;
    if (zero.empty()) return;
    for (int c = 0; c < channels_; ++c) {
      std::fill_n(&gradient.at(c, y, zero.first), zero.last - zero.first + 1, 0.0f);
    }
  };
  Interval bucket = columns_of(begin);
  zero_row(begin, bucket, begin > 0 ? columns_of(begin - 1) : Interval());
  const Eigen::Index plane = gradient.plane_size();
  for (int y = begin; y < end; ++y) {
    // Channel 0 of row y + 1 and the distance between its channels.
    float* below_row = nullptr;
    Eigen::Index below_plane = plane;
    if (y + 2 < end) {
      // Row y + 2 is zeroed in the next step, mostly where the last backward wrote it: request
      // its lines for writing now (the 3 MB map does not stay in cache between calls).
      const Interval& guess = written_[size_t(y + 2)];
      for (int c = 0; c < channels_ && !guess.empty(); ++c) {
        const float* row = &gradient.at(c, y + 2, 0);
        for (int x = guess.first; x <= guess.last; x += kFloatsPerLine) {
          __builtin_prefetch(row + x, 1);
        }
        __builtin_prefetch(row + guess.last, 1);
      }
    }
    if (y + 1 < end) {
      const Interval below = columns_of(y + 1);
      zero_row(y + 1, below, bucket);
      bucket = below;
      below_row = &gradient.at(0, y + 1, 0);
    } else if (y + 1 < height_ && !bucket.empty()) {
      // The next thread's first row: this thread's adds to it wait here.
      border.row = y + 1;
      border.columns = bucket;
      border.values.assign(size_t(channels_) * size_t(width_), 0.0f);
      below_row = border.values.data();
      below_plane = width_;
    }
    for (int c = 0; c < channels_; ++c) {
      // One channel at a time: a channel's stores and the next channel's loads lie a plane apart
      // (1 MB at 512², the same low 12 address bits), which stalls loads behind stores.
      float* const row0 = &gradient.at(c, y, 0);
      float* const row1 = below_row ? below_row + c * below_plane : row0;
      for (int i = bucket_begin_[size_t(y)]; i < bucket_begin_[size_t(y) + 1]; ++i) {
        const size_t slot = size_t(slots_[size_t(i)]);
        const CompactTap& t = taps[slot];
        const float g = gradients[size_t(pixels[slot]) * size_t(channels_) + size_t(c)];
        float* const bottom = t.y1 == y ? row0 : row1;  // a one-row map: y1 = y0
        const float w00 = (1 - t.wx) * (1 - t.wy), w10 = t.wx * (1 - t.wy);
        const float w01 = (1 - t.wx) * t.wy, w11 = t.wx * t.wy;
        row0[t.x0] += w00 * g;
        row0[t.x1] += w10 * g;
        bottom[t.x0] += w01 * g;
        bottom[t.x1] += w11 * g;
      }
    }
  }
}

void TextureSplats::add_borders(PlanarMap& gradient) {
  for (const Border& border : borders_) {
    if (border.row < 0) continue;
    for (int c = 0; c < channels_; ++c) {
      const float* from = &border.values[size_t(c) * size_t(width_)];
      for (int x = border.columns.first; x <= border.columns.last; ++x) {
        gradient.at(c, border.row, x) += from[x];
      }
    }
  }
}

}  // namespace meshinv::render
