#include "core/nn/narrow_conv2d.h"

#include <omp.h>

#include <algorithm>
#include <cstring>
#include <vector>

#include "core/nn/padding.h"
#include "geometry/float_lanes.h"

namespace meshinv::nn {
namespace {

// Above this many output channels the im2col product is compute bound again (bench:
// generator_bench BM_Conv).
constexpr int kMaxNarrowOutputs = 4;

// One FloatLanes of columns (geometry/float_lanes.h: one AVX-512 register).
constexpr int kLanes = kFloatLanes;
constexpr int kMaxVectors = 4;
// The input gradient's chunks are at most 2 vectors: 4 channels × 4 vectors of accumulators with
// pinned loads made GCC spill them (measured slower than either alternative).
constexpr int kGradientVectors = 2;

// Pins a loaded vector to a register. Otherwise GCC 12 folds the load into every FMA that uses
// it (one memory operand per output or channel), and the kernels are load bound: forward 50 →
// 80 GMAC/s, input gradient 38 → 49 with the head's data in cache. An empty asm, no
// instruction; without AVX-512 there is no register class for 64-byte vectors and it is left
// out.
inline void pin_to_register(FloatLanes& lanes) {
#if defined(__AVX512F__)
  asm("" : "+v"(lanes));
#else
  (void)lanes;
#endif
}

// Columns [start, start + 16·vectors) of a row, whose sums stay in registers for the whole
// reduction.
struct Chunk {
  int start, vectors;
};

// Chunks covering [0, width), the widest that fit, the last one moved back to end at the edge
// (recomputing a few columns instead of a scalar tail); one chunk for a row narrower than that.
std::vector<Chunk> plan_chunks(int width, int max_vectors) {
  std::vector<Chunk> chunks;
  for (int j = 0; j < width;) {
    int vectors = max_vectors;
    while (vectors > 1 && j + vectors * kLanes > width) vectors /= 2;
    const int start = std::max(0, std::min(j, width - vectors * kLanes));
    chunks.push_back({start, vectors});
    j = start + vectors * kLanes;
  }
  return chunks;
}

// One thread's copies of the input rows its output row reads, padded in x (by padded_source, so
// exact for every mode) and wide enough for the widest chunk: row r of channel c at
// (c·K + r mod K)·width. Reading x in place would touch the same cache sets for every channel
// (planes 512 KB apart at 512 × 256), evicting each row before the next output row reuses it;
// here consecutive output rows of a thread copy one new row per channel.
struct InputRows {
  int width, sample = -1, begin = 0, end = 0;  // rows [begin, end) of `sample` are held
  std::vector<float> values;
};

template <int K>
void load_rows(const Tensor& x, const std::vector<int>& sources, int b, int i, InputRows& rows) {
  constexpr int p = K / 2;
  const int w = x.w(), lo = std::max(0, i - p), hi = std::min(x.h(), i + p + 1);
  const bool reuse = b == rows.sample && lo >= rows.begin && lo <= rows.end;
  for (int r = reuse ? rows.end : lo; r < hi; ++r) {
    for (int c = 0; c < x.c(); ++c) {
      const float* in = x.plane(b, c) + Eigen::Index(r) * w;
      float* out = rows.values.data() + size_t(c * K + r % K) * rows.width;
      std::memcpy(out + p, in, sizeof(float) * size_t(w));
      for (int q = 0; q < p; ++q) out[q] = sources[size_t(q)] >= 0 ? in[sources[size_t(q)]] : 0;
      for (int q = w + p; q < w + 2 * p; ++q)
        out[q] = sources[size_t(q)] >= 0 ? in[sources[size_t(q)]] : 0;
    }
  }
  rows.end = reuse ? std::max(rows.end, hi) : hi;
  rows.begin = reuse ? std::max(rows.begin, rows.end - K) : lo;
  rows.sample = b;
}

// Columns [start, start + 16·V) of output row i: Σ over channels, the kernel rows inside the
// image and the taps of weight(o, c, a, e) · padded x(c, i + a − p, start + lane + e), each
// loaded vector feeding all O outputs' accumulators; stored to y.
template <int K, int O, int V>
void forward_chunk(const InputRows& rows, const Tensor& weight, const float* bias, int b, int i,
                   int start, Tensor& y) {
  constexpr int p = K / 2;
  const int h = y.h(), w = y.w();
  const Eigen::Index output_stride = weight.sample_size();
  FloatLanes acc[O][V];
  for (int o = 0; o < O; ++o) {
    for (int v = 0; v < V; ++v) acc[o][v] = FloatLanes{} + (bias ? bias[o] : 0.0f);
  }
  const int first = std::max(0, p - i), end = std::min(K, h - i + p);  // zero rows in y
  for (int c = 0; c < weight.c(); ++c) {
    for (int a = first; a < end; ++a) {
      const float* in = rows.values.data() + size_t(c * K + (i + a - p) % K) * rows.width + start;
      const float* taps = weight.data() + (Eigen::Index(c) * K + a) * K;
      for (int e = 0; e < K; ++e) {
        FloatLanes lanes[V];
        for (int v = 0; v < V; ++v) {
          lanes[v] = load_lanes(in + e + v * kLanes);
          pin_to_register(lanes[v]);
        }
        for (int o = 0; o < O; ++o) {
          const float tap = taps[o * output_stride + e];
          for (int v = 0; v < V; ++v) acc[o][v] += tap * lanes[v];
        }
      }
    }
  }
  const int count = std::min(V * kLanes, w - start);  // fewer only in a narrow row
  for (int o = 0; o < O; ++o) {
    float* out = y.plane(b, o) + Eigen::Index(i) * w + start;
    if (count == V * kLanes) {
      std::memcpy(out, acc[o], sizeof acc[o]);
    } else {
      std::memcpy(out, acc[o], sizeof(float) * size_t(count));
    }
  }
}

template <int K, int O>
void forward(const Tensor& x, const Tensor& weight, const float* bias, PaddingMode mode_w,
             Tensor& y) {
  constexpr int p = K / 2;
  const int w = x.w();
  const std::vector<Chunk> chunks = plan_chunks(w, kMaxVectors);
  std::vector<int> sources(size_t(w + 2 * p));  // padded position → x column, −1: a zero
  for (int q = 0; q < w + 2 * p; ++q) sources[size_t(q)] = padded_source(q - p, w, mode_w);
  const int row_width = std::max(w, kLanes) + 2 * p;
#pragma omp parallel
  {
    InputRows rows{row_width, -1, 0, 0, std::vector<float>(size_t(x.c()) * K * row_width, 0.0f)};
#pragma omp for schedule(static)
    for (int task = 0; task < x.n() * x.h(); ++task) {
      const int b = task / x.h(), i = task % x.h();
      load_rows<K>(x, sources, b, i, rows);
      for (const Chunk& chunk : chunks) {
        if (chunk.vectors == 4) {
          forward_chunk<K, O, 4>(rows, weight, bias, b, i, chunk.start, y);
        } else if (chunk.vectors == 2) {
          forward_chunk<K, O, 2>(rows, weight, bias, b, i, chunk.start, y);
        } else {
          forward_chunk<K, O, 1>(rows, weight, bias, b, i, chunk.start, y);
        }
      }
    }
  }
}

template <int K>
void forward_outputs(const Tensor& x, const Tensor& weight, const float* bias, PaddingMode mode_w,
                     Tensor& y) {
  switch (weight.n()) {
    case 1:
      return forward<K, 1>(x, weight, bias, mode_w, y);
    case 2:
      return forward<K, 2>(x, weight, bias, mode_w, y);
    case 3:
      return forward<K, 3>(x, weight, bias, mode_w, y);
    default:
      return forward<K, 4>(x, weight, bias, mode_w, y);
  }
}

// The dy rows one input-gradient row reads, each zero-padded by K − 1 columns on both sides (and
// to at least a chunk): row (o, a) holds dy(o, i + p − a) from column 2p, or is absent.
struct GradientRows {
  int width, first, end;  // kernel rows [first, end) are inside the image
  std::vector<float> values;
};

// The gradient of C_b channels c0… at padded positions [start, start + 16·V) of row i, i.e. of
// x's column start − p + lane before the padding's adjoint: Σ_{o,a,e} weight(o, c, a, e) ·
// dy(o, i + p − a, start − p + lane + p − e); each dy vector feeds all C_b channels.
template <int K, int Cb, int V>
void gradient_sums(const Tensor& weight, const GradientRows& rows, int c0, int start,
                   FloatLanes (&acc)[Cb][V]) {
  constexpr int p = K / 2;
  for (int c = 0; c < Cb; ++c) {
    for (int v = 0; v < V; ++v) acc[c][v] = FloatLanes{};
  }
  for (int o = 0; o < weight.n(); ++o) {
    for (int a = rows.first; a < rows.end; ++a) {
      const float* in = rows.values.data() + size_t(o * K + a) * rows.width + start + 2 * p;
      const float* taps = weight.data() + ((Eigen::Index(o) * weight.c() + c0) * K + a) * K;
      for (int e = 0; e < K; ++e) {
        FloatLanes lanes[V];
        for (int v = 0; v < V; ++v) {
          lanes[v] = load_lanes(in - e + v * kLanes);
          pin_to_register(lanes[v]);
        }
        for (int c = 0; c < Cb; ++c) {
          const float tap = taps[c * K * K + e];
          for (int v = 0; v < V; ++v) acc[c][v] += tap * lanes[v];
        }
      }
    }
  }
}

// Stores one chunk of gradient_sums: positions inside the row into dx, the padding positions
// into `border` (2p per channel: padded positions 0…p−1, then w + p…w + 2p − 1), to be added
// into the columns they copy once all chunks are stored.
template <int K, int Cb, int V>
void gradient_chunk(const Tensor& weight, const GradientRows& rows, int b, int i, int c0, int start,
                    float* border, Tensor& dx) {
  constexpr int p = K / 2;
  const int w = dx.w();
  FloatLanes acc[Cb][V];
  gradient_sums<K, Cb, V>(weight, rows, c0, start, acc);
  const int end = start + V * kLanes;
  const int lo = std::max(start, p), hi = std::min(end, p + w);  // positions inside the row
  for (int c = 0; c < Cb; ++c) {
    float sums[V * kLanes];
    std::memcpy(sums, acc[c], sizeof sums);
    float* out = dx.plane(b, c0 + c) + Eigen::Index(i) * w;
    if (lo == start && hi == end) {
      std::memcpy(out + start - p, sums, sizeof sums);  // whole registers, the common case
    } else if (lo < hi) {
      std::memcpy(out + lo - p, sums + (lo - start), sizeof(float) * size_t(hi - lo));
    }
    float* padding = border + (c0 + c) * 2 * p;
    for (int t = start; t < std::min(end, p); ++t) padding[t] = sums[t - start];
    for (int t = std::max(start, p + w); t < std::min(end, w + 2 * p); ++t)
      padding[t - w] = sums[t - start];
  }
}

template <int K, int Cb>
void gradient_block(const Tensor& weight, const GradientRows& rows,
                    const std::vector<Chunk>& chunks, int b, int i, int c0, float* border,
                    Tensor& dx) {
  static_assert(kGradientVectors == 2);
  for (const Chunk& chunk : chunks) {
    if (chunk.vectors == 2) {
      gradient_chunk<K, Cb, 2>(weight, rows, b, i, c0, chunk.start, border, dx);
    } else {
      gradient_chunk<K, Cb, 1>(weight, rows, b, i, c0, chunk.start, border, dx);
    }
  }
}

template <int K>
void backward(const Tensor& dy, const Tensor& weight, PaddingMode mode_w, Tensor& dx) {
  constexpr int p = K / 2, kBlock = 4;  // channels per register block
  const int h = dy.h(), w = dy.w(), channels = weight.c(), outs = weight.n();
  // Chunks over the padded row, so that the padding positions' gradients come out of the same
  // registers; the dy rows are wide enough for the widest chunk's taps.
  const std::vector<Chunk> chunks = plan_chunks(w + 2 * p, kGradientVectors);
  const int row_width = std::max(w + 2 * p, kLanes) + 2 * p;
#pragma omp parallel
  {
    GradientRows rows{row_width, 0, 0, std::vector<float>(size_t(outs) * K * row_width, 0.0f)};
    std::vector<float> border(size_t(channels) * 2 * p);
#pragma omp for schedule(static)
    for (int task = 0; task < dy.n() * h; ++task) {
      const int b = task / h, i = task % h;
      rows.first = std::max(0, i + p - h + 1);
      rows.end = std::min(K, i + p + 1);
      for (int o = 0; o < outs; ++o) {
        for (int a = rows.first; a < rows.end; ++a) {
          std::memcpy(rows.values.data() + size_t(o * K + a) * row_width + 2 * p,
                      dy.plane(b, o) + Eigen::Index(i + p - a) * w, sizeof(float) * size_t(w));
        }
      }
      int c0 = 0;
      for (; c0 + kBlock <= channels; c0 += kBlock)
        gradient_block<K, kBlock>(weight, rows, chunks, b, i, c0, border.data(), dx);
      for (; c0 < channels; ++c0)
        gradient_block<K, 1>(weight, rows, chunks, b, i, c0, border.data(), dx);
      // The padding's adjoint: a padded position's gradient adds into the column it read.
      for (int k = 0; k < 2 * p; ++k) {
        const int source = padded_source(k < p ? k - p : w + k - p, w, mode_w);
        if (source < 0) continue;
        for (int c = 0; c < channels; ++c)
          dx.plane(b, c)[Eigen::Index(i) * w + source] += border[size_t(c * 2 * p + k)];
      }
    }
  }
}

}  // namespace

bool narrow_conv2d_applies(const Conv2dOptions& o, int out_channels) {
  const bool odd_square = o.kernel_h == o.kernel_w && (o.kernel_h == 3 || o.kernel_h == 5);
  return odd_square && o.dilation_h == 1 && o.dilation_w == 1 && o.stride_h == 1 &&
         o.stride_w == 1 && o.pad_h == o.kernel_h / 2 && o.pad_w == o.kernel_w / 2 &&
         o.mode_h == PaddingMode::zeros && out_channels <= kMaxNarrowOutputs;
}

void narrow_conv2d(const Tensor& x, const Tensor& weight, const float* bias,
                   const Conv2dOptions& options, Tensor& y) {
  y.resize(x.n(), weight.n(), x.h(), x.w());
  if (options.kernel_h == 3) {
    forward_outputs<3>(x, weight, bias, options.mode_w, y);
  } else {
    forward_outputs<5>(x, weight, bias, options.mode_w, y);
  }
}

void narrow_conv2d_backward(const Tensor& dy, const Tensor& weight, const Conv2dOptions& options,
                            Tensor& dx) {
  dx.resize(dy.n(), weight.c(), dy.h(), dy.w());
  if (options.kernel_h == 3) {
    backward<3>(dy, weight, options.mode_w, dx);
  } else {
    backward<5>(dy, weight, options.mode_w, dx);
  }
}

}  // namespace meshinv::nn
