// Per-layer, per-operation profile of the official-size ConvMesh generator (issue 23): forward and
// forward + VJP to z (the inversion's step, inference-mode CBNs, no weight gradients) at batch 1
// and 8, CPU time and share per operation, and an estimate of the bytes each moves.
//
// The generator has no per-operation hooks, so this replays Generator::forward/backward step by
// step (core/prior/generator.cpp, core/prior/res_block_up.cpp) with the same core/nn calls on the
// same shapes and weight scales (ResBlockUp's layers are public; its forward and backward are
// re-sequenced here, op by op, Winograd convolutions with their fused CBN → LeakyReLU epilogue
// as one operation), timing each call. The real Generator runs in the same process
// for the end-to-end time the replay should add up to (the "replay / real" line).
//
// Bytes are an estimate: the tensors each call reads and writes once (float32), weights
// included, caches ignored; for a Winograd layer also its transformed tiles (36/16 of the input
// and output per tile, written and read once each) — what an unfused pass costs at best.
// The split inside a convolution (gather, GEMM, Winograd transforms) is not visible from here:
// perf gives it (docs/performance.md, "Per-operation profile").
//
// Run: OMP_NUM_THREADS=1 build/bench/generator_profile [repeats=5] [batches=1,8] [replay-only]
#include <malloc.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "bench/generator_inputs.h"
#include "core/nn/activations.h"
#include "core/nn/embedding.h"
#include "core/nn/linear.h"
#include "core/nn/upsample.h"
#include "core/prior/generator.h"
#include "core/prior/res_block_up.h"
#include "geometry/half_map.h"

using namespace meshinv;
using bench::classes;
using bench::random_tensor;

namespace {

double cpu_seconds() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}
double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
double bytes(const nn::Tensor& t) { return 4.0 * double(t.size()); }
double bytes(const nn::Shape& s) { return 4.0 * double(s.n) * s.c * s.h * s.w; }

struct Entry {
  double cpu = 0, wall = 0, bytes = 0;
};

// (layer, operation) → accumulated time over the timed repeats.
class Profile {
 public:
  template <class F>
  void time(const std::string& layer, const std::string& op, double moved, F&& f) {
    const double c0 = cpu_seconds(), w0 = wall_seconds();
    f();
    const double c1 = cpu_seconds(), w1 = wall_seconds();
    if (!recording) return;
    Entry& e = entries[{layer, op}];
    e.cpu += c1 - c0;
    e.wall += w1 - w0;
    e.bytes += moved;
  }
  bool recording = false;
  std::map<std::pair<std::string, std::string>, Entry> entries;
};

void randomize(nn::Tensor& t, float bound, std::mt19937& rng) {
  std::uniform_real_distribution<float> u(-bound, bound);
  for (Eigen::Index i = 0; i < t.size(); ++i) t.data()[i] = u(rng);
}

// Whether Conv2d takes the Winograd path (core/nn/conv2d.cpp, uses_winograd) — for the label only.
bool winograd_path(const nn::Conv2d& conv, const nn::Shape& in) {
  const nn::Conv2dOptions& o = conv.options();
  return o.kernel_h == 3 && o.kernel_w == 3 && conv.in_channels() >= 16 &&
         conv.out_channels() >= 16 && int64_t(in.h) * in.w >= 64 * 32;
}
std::string conv_kind(const nn::Conv2d& conv, const nn::Shape& in) {
  const nn::Conv2dOptions& o = conv.options();
  if (o.kernel_h == 1) return "conv 1x1 shortcut (GEMM)";
  if (conv.out_channels() <= 4) return "conv 5x5 head (direct)";
  return winograd_path(conv, in) ? "conv 3x3 Winograd" : "conv 3x3 im2col+GEMM";
}
double conv_bytes(const nn::Conv2d& conv, const nn::Shape& in, const nn::Shape& out) {
  double b = bytes(in) + bytes(out) + 4.0 * double(conv.weight.value.size());
  if (winograd_path(conv, in)) {
    const double tiles = double(in.n) * std::ceil(out.h / 4.0) * std::ceil(out.w / 4.0);
    // V (in × 36 per tile) and M (out × 36 per tile), each written and read once, and U_k.
    b += 2.0 * 4.0 * tiles * 36.0 * (conv.in_channels() + conv.out_channels()) +
         4.0 * 36.0 * conv.in_channels() * conv.out_channels();
  }
  return b;
}

// One ResBlockUp and its activations, run as ResBlockUp::forward / backward do.
struct Block {
  std::string name;
  prior::ResBlockUp block;
  nn::Tensor hidden1, activated1, hidden2, activated2, y, ga, gb;
  const nn::Tensor* x = nullptr;
  Block(const std::string& n, int in, int out, int code, std::mt19937& rng)
      : name(n), block(n, in, out, code) {
    int fan_in = 1;
    for (nn::Parameter* p : block.parameters()) {
      if (p->name.size() > 7 && p->name.compare(p->name.size() - 7, 7, ".weight") == 0)
        fan_in = int(p->value.sample_size());
      randomize(p->value, 1.0f / std::sqrt(float(fan_in)), rng);
    }
    for (nn::ConditionalBatchNorm* norm : {&block.norm1, &block.norm2}) {
      norm->norm.running_mean.set_zero();
      norm->norm.running_var.flat().setOnes();
    }
  }
  static void conv_forward_free(Profile& p, const std::string& layer, nn::Conv2d& conv,
                                const nn::Tensor& in, nn::Tensor& out) {
    p.time(layer, conv_kind(conv, in.shape()),
           conv_bytes(conv, in.shape(), conv.output_shape(in.shape())),
           [&] { conv.forward(in, out); });
  }
  void conv_forward(Profile& p, nn::Conv2d& conv, const nn::Tensor& in, nn::Tensor& out) {
    const std::string kind = conv_kind(conv, in.shape());
    p.time(name, kind, conv_bytes(conv, in.shape(), conv.output_shape(in.shape())),
           [&] { conv.forward(in, out); });
  }
  void conv_backward(Profile& p, nn::Conv2d& conv, const nn::Tensor& dy, nn::Tensor& dx,
                     const nn::Shape& in) {
    const std::string kind = conv_kind(conv, in) + " dx";
    p.time(name, kind, conv_bytes(conv, in, dy.shape()), [&] { conv.backward(dy, &dx, false); });
  }
  // A Winograd convolution with CBN → LeakyReLU (and the residual) in its store, as
  // ResBlockUp::forward runs it in inference mode: the conv's bytes, x̂ written, the residual read.
  void fused_conv_forward(Profile& p, nn::Conv2d& conv, nn::ConditionalBatchNorm& norm,
                          const nn::Tensor& in, const nn::Tensor& code, const nn::Tensor* residual,
                          nn::Tensor& out) {
    const nn::Shape shape = conv.output_shape(in.shape());
    const std::string kind =
        conv_kind(conv, in.shape()) + (residual ? " + CBN+LReLU+res" : " + CBN+LReLU") + " (fused)";
    p.time(name, kind, conv_bytes(conv, in.shape(), shape) + (residual ? 2 : 1) * bytes(shape),
           [&] {
             const nn::WinogradEpilogue epilogue =
                 norm.leaky_relu_epilogue(code, shape, nn::kLeakyReluSlope, residual);
             conv.forward(in, out, &epilogue);
           });
  }
  void forward(Profile& p, const nn::Tensor& input, const nn::Tensor& code) {
    x = &input;
    prior::ResBlockUp& b = block;
    const nn::Shape hidden = b.conv1.output_shape(input.shape());
    if (b.conv1.fuses_epilogue(input.shape())) {
      fused_conv_forward(p, b.conv1, b.norm1, input, code, nullptr, activated1);
    } else {
      conv_forward(p, b.conv1, input, hidden1);
      p.time(name, "CBN", 2 * bytes(hidden1), [&] { b.norm1.forward(hidden1, code, activated1); });
      p.time(name, "LeakyReLU", 2 * bytes(activated1),
             [&] { nn::leaky_relu(activated1, nn::kLeakyReluSlope, activated1); });
    }
    const nn::Tensor* residual = &input;
    if (b.shortcut) {
      conv_forward(p, *b.shortcut, input, y);
      residual = &y;
    }
    if (b.conv2.fuses_epilogue(hidden)) {
      fused_conv_forward(p, b.conv2, b.norm2, activated1, code, residual, y);
      return;
    }
    conv_forward(p, b.conv2, activated1, hidden2);
    p.time(name, "CBN", 2 * bytes(hidden2), [&] { b.norm2.forward(hidden2, code, activated2); });
    p.time(name, "LeakyReLU", 2 * bytes(activated2),
           [&] { nn::leaky_relu(activated2, nn::kLeakyReluSlope, activated2); });
    y.resize(activated2.shape());
    p.time(name, "residual add", 3 * bytes(y),
           [&] { y.flat() = activated2.flat() + residual->flat(); });
  }
  // dy → dx (into `dx`), code gradient accumulated.
  void backward(Profile& p, const nn::Tensor& dy, nn::Tensor& dx, nn::Tensor& code_gradient) {
    prior::ResBlockUp& b = block;
    p.time(name, "CBN+LeakyReLU dx", 3 * bytes(dy), [&] {
      b.norm2.leaky_relu_backward(activated2, dy, nn::kLeakyReluSlope, gb, code_gradient, false);
    });
    conv_backward(p, b.conv2, gb, ga, activated1.shape());
    p.time(name, "CBN+LeakyReLU dx", 3 * bytes(ga), [&] {
      b.norm1.leaky_relu_backward(activated1, ga, nn::kLeakyReluSlope, gb, code_gradient, false);
    });
    conv_backward(p, b.conv1, gb, dx, x->shape());
    if (b.shortcut) {
      conv_backward(p, *b.shortcut, dy, ga, x->shape());
      p.time(name, "residual add dx", 3 * bytes(dx), [&] { dx.flat() += ga.flat(); });
    } else {
      p.time(name, "residual add dx", 3 * bytes(dx), [&] { dx.flat() += dy.flat(); });
    }
  }
};

// The official generator, replayed (Generator::forward / backward's order).
class Replay {
 public:
  explicit Replay(const prior::GeneratorConfig& c) : config(c), rng(1) {
    const int code_size = c.code_dim();
    const std::array<int, 9>& w = c.widths;
    emb.emplace("emb_class", c.class_count, c.latent_dim);
    fc.emplace("fc", code_size, w[0] * c.base_height() * c.base_width());
    randomize(emb->weight.value, 1.0f, rng);
    randomize(fc->weight.value, 1.0f / std::sqrt(float(code_size)), rng);
    randomize(fc->bias.value, 1.0f / std::sqrt(float(code_size)), rng);
    const char* names[] = {"blk1", "blk2", "blk3a", "blk3b", "blk4", "blk5", "blk6"};
    for (int i = 0; i < 7; ++i)
      blocks.emplace_back(new Block(names[i], w[i], w[i + 1], code_size, rng));
    mesh_block.reset(new Block("blk3_mesh", w[2], w[8], code_size, rng));
    nn::Conv2dOptions head;
    head.kernel_h = head.kernel_w = 5;
    head.pad_h = head.pad_w = 2;
    head.mode_w = nn::PaddingMode::replicate;
    conv_final.emplace("conv_final", w[7], 3, head);
    conv_mesh.emplace("conv_mesh", w[8], 3, head);
    for (nn::Conv2d* conv : {&*conv_final, &*conv_mesh}) {
      const float bound = 1.0f / std::sqrt(float(conv->weight.value.sample_size()));
      randomize(conv->weight.value, bound, rng);
      randomize(conv->bias.value, bound, rng);
    }
    up.resize(6);
  }

  void forward(Profile& p, const nn::Tensor& z, const std::vector<int64_t>& classes) {
    const int n = z.n();
    p.time("code+fc", "embedding/copies", 0, [&] {
      code.resize(n, config.code_dim());
      code.rows().leftCols(config.latent_dim) = z.rows();
      emb->forward(classes, embedding);
      code.rows().rightCols(config.latent_dim) = embedding.rows();
    });
    p.time("code+fc", "linear (fc)", 4.0 * fc->weight.value.size(), [&] {
      fc->forward(code, fc_out);
      fc_out.resize(n, config.widths[0], config.base_height(), config.base_width());
    });
    const nn::Tensor* input = &fc_out;
    const int upsamplings = 2 + config.texture_upsamplings();
    for (size_t i = 0; i < 6; ++i) {
      Block& b = *blocks[i];
      b.forward(p, *input, code);
      if (int(i) < upsamplings) {
        p.time(b.name, "upsample 2x", 5 * bytes(b.y), [&] { nn::upsample_nearest2x(b.y, up[i]); });
        input = &up[i];
      } else {
        input = &b.y;
      }
      if (i == 1) trunk = input;
    }
    Block& b6 = *blocks[6];
    b6.forward(p, *input, code);
    p.time("head (texture)", "LeakyReLU", 2 * bytes(b6.y),
           [&] { nn::leaky_relu(b6.y, nn::kLeakyReluSlope, b6.y); });
    Block::conv_forward_free(p, "head (texture)", *conv_final, b6.y, texture_half);
    p.time("head (texture)", "tanh", 2 * bytes(texture_half),
           [&] { nn::tanh(texture_half, texture_half); });
    p.time("head (texture)", "symmetrize", 3 * bytes(texture_half), [&] {
      texture.resize(n, 3, texture_half.h(), 2 * texture_half.w());
      for (int s = 0; s < n; ++s)
        symmetrize_half_map(texture_half.sample(s), 3, texture_half.h(), texture_half.w(),
                            texture.sample(s));
    });
    // Mesh head.
    Block& bm = *mesh_block;
    bm.forward(p, *trunk, code);
    p.time("head (mesh)", "LeakyReLU", 2 * bytes(bm.y),
           [&] { nn::leaky_relu(bm.y, nn::kLeakyReluSlope, bm.y); });
    Block::conv_forward_free(p, "head (mesh)", *conv_mesh, bm.y, mesh_half);
    p.time("head (mesh)", "symmetrize", 3 * bytes(mesh_half), [&] {
      mesh.resize(n, 3, mesh_half.h(), 2 * mesh_half.w());
      for (int s = 0; s < n; ++s) {
        PlanarMap map(3, mesh_half.h(), mesh_half.w());
        map.values =
            Eigen::Map<const Eigen::VectorXf>(mesh_half.sample(s), mesh_half.sample_size());
        adjust_poles(map);
        symmetrize_half_map(map.values.data(), 3, mesh_half.h(), mesh_half.w(), mesh.sample(s));
      }
    });
  }

  void backward(Profile& p, const nn::Tensor& texture_gradient, const nn::Tensor& mesh_gradient) {
    const int n = code.n();
    p.time("code+fc", "embedding/copies", 0, [&] {
      code_gradient.resize(code.shape());
      code_gradient.set_zero();
      trunk_gradient.resize(trunk->shape());
      trunk_gradient.set_zero();
    });
    p.time("head (texture)", "symmetrize dx", 3 * bytes(texture_half), [&] {
      ga.resize(n, 3, texture_gradient.h(), texture_gradient.w() / 2);
      for (int s = 0; s < n; ++s)
        symmetrize_half_map_adjoint(texture_gradient.sample(s), 3, texture_gradient.h(), ga.w(),
                                    ga.sample(s));
    });
    p.time("head (texture)", "tanh dx", 3 * bytes(ga),
           [&] { nn::tanh_backward(texture_half, ga, ga); });
    Block& b6 = *blocks[6];
    p.time("head (texture)", conv_kind(*conv_final, b6.y.shape()) + " dx",
           conv_bytes(*conv_final, b6.y.shape(), ga.shape()),
           [&] { conv_final->backward(ga, &gb, false); });
    p.time("head (texture)", "LeakyReLU dx", 3 * bytes(gb),
           [&] { nn::leaky_relu_backward(b6.y, gb, nn::kLeakyReluSlope, gb); });
    b6.backward(p, gb, ga, code_gradient);
    const int upsamplings = 2 + config.texture_upsamplings();
    for (size_t i = 5; i >= 2; --i) {
      Block& b = *blocks[i];
      if (int(i) < upsamplings) {
        p.time(b.name, "upsample 2x dx", 5 * bytes(b.y),
               [&] { nn::upsample_nearest2x_backward(ga, gb); });
      } else {
        std::swap(ga, gb);
      }
      b.backward(p, gb, ga, code_gradient);
    }
    p.time("trunk", "residual add dx", 3 * bytes(ga), [&] { trunk_gradient.flat() += ga.flat(); });
    Block& bm = *mesh_block;
    p.time("head (mesh)", "symmetrize dx", 3 * bytes(mesh_gradient), [&] {
      ga.resize(n, 3, mesh_gradient.h(), mesh_gradient.w() / 2);
      for (int s = 0; s < n; ++s) {
        symmetrize_half_map_adjoint(mesh_gradient.sample(s), 3, mesh_gradient.h(), ga.w(),
                                    ga.sample(s));
        PlanarMap g(3, ga.h(), ga.w());
        g.values = Eigen::Map<const Eigen::VectorXf>(ga.sample(s), ga.sample_size());
        adjust_poles_adjoint(g);
        Eigen::Map<Eigen::VectorXf>(ga.sample(s), ga.sample_size()) = g.values;
      }
    });
    p.time("head (mesh)", conv_kind(*conv_mesh, bm.y.shape()) + " dx",
           conv_bytes(*conv_mesh, bm.y.shape(), ga.shape()),
           [&] { conv_mesh->backward(ga, &gb, false); });
    p.time("head (mesh)", "LeakyReLU dx", 3 * bytes(gb),
           [&] { nn::leaky_relu_backward(bm.y, gb, nn::kLeakyReluSlope, gb); });
    bm.backward(p, gb, ga, code_gradient);
    p.time("trunk", "residual add dx", 3 * bytes(ga), [&] { trunk_gradient.flat() += ga.flat(); });
    for (int i = 1; i >= 0; --i) {
      Block& b = *blocks[size_t(i)];
      nn::Tensor& dy = i == 1 ? trunk_gradient : ga;
      p.time(b.name, "upsample 2x dx", 5 * bytes(b.y),
             [&] { nn::upsample_nearest2x_backward(dy, gb); });
      b.backward(p, gb, ga, code_gradient);
    }
    p.time("code+fc", "linear (fc) dx", 4.0 * fc->weight.value.size(), [&] {
      ga.resize(n, fc->out_features());
      fc->backward(ga, &gb, false);
      code_gradient.flat() += gb.flat();
    });
  }

  prior::GeneratorConfig config;
  std::mt19937 rng;
  std::optional<nn::Embedding> emb;
  std::optional<nn::Linear> fc;
  std::vector<std::unique_ptr<Block>> blocks;
  std::unique_ptr<Block> mesh_block;
  std::optional<nn::Conv2d> conv_final, conv_mesh;
  std::vector<nn::Tensor> up;
  const nn::Tensor* trunk = nullptr;
  nn::Tensor embedding, code, fc_out, texture_half, texture, mesh_half, mesh;
  nn::Tensor code_gradient, trunk_gradient, ga, gb;
};

// Minimum CPU and wall seconds of the real Generator over `repeats` calls.
std::pair<double, double> real_generator(int batch, bool vjp, int repeats) {
  prior::Generator g{prior::GeneratorConfig()};
  g.initialize_weights(1);
  const nn::Tensor z = random_tensor({batch, 64, 1, 1}, 3);
  const prior::GeneratorOutput& out = g.forward(z, classes(batch));
  const nn::Tensor tg = random_tensor(out.texture.shape(), 5);
  const nn::Tensor mg = random_tensor(out.mesh_map.shape(), 6);
  nn::Tensor zg;
  if (vjp) g.backward(tg, mg, &zg, false);
  double best_cpu = 1e30, best_wall = 1e30;
  for (int r = 0; r < repeats; ++r) {
    const double c0 = cpu_seconds(), w0 = wall_seconds();
    g.forward(z, classes(batch));
    if (vjp) g.backward(tg, mg, &zg, false);
    best_cpu = std::min(best_cpu, cpu_seconds() - c0);
    best_wall = std::min(best_wall, wall_seconds() - w0);
  }
  return {best_cpu, best_wall};
}

void print_table(const std::string& title, const std::map<std::string, Entry>& rows,
                 double total_cpu, int repeats, size_t limit) {
  std::vector<std::pair<std::string, Entry>> sorted(rows.begin(), rows.end());
  std::sort(sorted.begin(), sorted.end(),
            [](const auto& a, const auto& b) { return a.second.cpu > b.second.cpu; });
  std::printf("\n%s\n", title.c_str());
  std::printf("| %-44s | %10s | %7s | %10s | %9s |\n", "", "CPU ms", "share", "MB moved", "GB/s");
  std::printf("|%s|%s|%s|%s|%s|\n", std::string(46, '-').c_str(), std::string(12, '-').c_str(),
              std::string(9, '-').c_str(), std::string(12, '-').c_str(),
              std::string(11, '-').c_str());
  size_t shown = 0;
  for (const auto& [name, e] : sorted) {
    if (shown++ == limit) break;
    const double ms = 1e3 * e.cpu / repeats, mb = 1e-6 * e.bytes / repeats;
    std::printf("| %-44s | %10.2f | %6.1f%% | %10.1f | %9.2f |\n", name.c_str(), ms,
                100.0 * e.cpu / total_cpu, mb, e.cpu > 0 ? mb / ms : 0.0);
  }
}

}  // namespace

int main(int argc, char** argv) {
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  const int repeats = argc > 1 ? std::atoi(argv[1]) : 5;
  std::vector<int> batches = {1, 8};
  if (argc > 2) {
    batches.clear();
    std::stringstream list(argv[2]);
    for (std::string item; std::getline(list, item, ',');)
      batches.push_back(std::atoi(item.c_str()));
  }
  // "replay-only": skip the real Generator (for perf, whose samples it would mix in).
  const bool real = !(argc > 3 && std::string(argv[3]) == "replay-only");
  const char* threads = std::getenv("OMP_NUM_THREADS");
  std::printf(
      "generator_profile: official config, %d timed repeats (after one warm-up), "
      "OMP_NUM_THREADS=%s\n",
      repeats, threads ? threads : "(unset)");
  Replay replay{prior::GeneratorConfig()};
  for (int batch : batches) {
    const nn::Tensor z = random_tensor({batch, 64, 1, 1}, 3);
    for (bool vjp : {false, true}) {
      Profile p;
      nn::Tensor tg, mg;
      for (int r = 0; r <= repeats; ++r) {
        p.recording = r > 0;
        replay.forward(p, z, classes(batch));
        if (vjp) {
          if (tg.size() == 0) {
            tg = random_tensor(replay.texture.shape(), 5);
            mg = random_tensor(replay.mesh.shape(), 6);
          }
          replay.backward(p, tg, mg);
        }
      }
      std::map<std::string, Entry> by_op, by_layer, by_pair;
      double total = 0, total_wall = 0, total_bytes = 0;
      for (const auto& [key, e] : p.entries) {
        std::string op = key.second;
        for (Entry* acc : {&by_op[op], &by_layer[key.first], &by_pair[key.first + " / " + op]}) {
          acc->cpu += e.cpu;
          acc->wall += e.wall;
          acc->bytes += e.bytes;
        }
        total += e.cpu;
        total_wall += e.wall;
        total_bytes += e.bytes;
      }
      const auto [real_cpu, real_wall] =
          real ? real_generator(batch, vjp, repeats) : std::pair<double, double>(0.0, 0.0);
      const std::string what =
          std::string(vjp ? "forward + VJP(z)" : "forward") + ", batch " + std::to_string(batch);
      std::printf(
          "\n=== %s: replay %.1f ms CPU (%.1f ms wall, %.0f MB moved) per call; real "
          "Generator min %.1f ms CPU (%.1f ms wall; 0: skipped); replay mean / real min %.3f ===\n",
          what.c_str(), 1e3 * total / repeats, 1e3 * total_wall / repeats,
          1e-6 * total_bytes / repeats, 1e3 * real_cpu, 1e3 * real_wall,
          real ? total / repeats / real_cpu : 0.0);
      print_table("by operation (" + what + ")", by_op, total, repeats, 100);
      print_table("by layer (" + what + ")", by_layer, total, repeats, 100);
      print_table("top 15 layer / operation (" + what + ")", by_pair, total, repeats, 15);
    }
  }
  return 0;
}
