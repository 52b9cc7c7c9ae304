#include "core/render/span_kernels.h"

#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "core/render/render_settings.h"
#include "geometry/camera.h"

using namespace meshinv;
using namespace meshinv::render;

namespace {

FloatLanes lanes_of(const float* values) { return load_lanes(values); }

// A random triangle in NDC (either orientation) with its precomputed per-face data.
struct RandomFace {
  std::array<Vec2, 3> v;
  float area2;
  BarycentricPlanes planes;
  TriangleEdges edges;
};

RandomFace random_face(std::mt19937& rng, int width, int height) {
  std::uniform_real_distribution<float> position(-0.5f, 0.5f), size(-0.15f, 0.15f);
  RandomFace f;
  do {
    const Vec2 centre(position(rng), position(rng));
    for (auto& p : f.v) p = centre + Vec2(size(rng), size(rng));
    f.area2 = doubled_area(f.v[0], f.v[1], f.v[2]);
  } while (std::abs(f.area2) < 1e-4f);
  f.planes = barycentric_planes(f.v, f.area2, width, height);
  f.edges = triangle_edges(f.v);
  return f;
}

}  // namespace

TEST_CASE("lane exp and soft miss match libm over the soft pass's range") {
  float x[kSpanLanes];
  double worst_exp = 0, worst_miss = 0;
  for (int step = 0; step < 20000; ++step) {
    for (int l = 0; l < kSpanLanes; ++l) x[l] = float(step * kSpanLanes + l) * 1.2e-4f;  // 0..38
    float e[kSpanLanes], m[kSpanLanes];
    store_lanes(exp_negative(lanes_of(x)), e);
    store_lanes(soft_miss(lanes_of(x)), m);
    for (int l = 0; l < kSpanLanes; ++l) {
      if (x[l] <= 87.0f) {
        const double exact = std::exp(-double(x[l]));
        worst_exp = std::max(worst_exp, std::abs(e[l] - exact) / exact);
      }
      const double exact_miss = -std::expm1(-double(x[l]));
      if (x[l] > 0) worst_miss = std::max(worst_miss, std::abs(m[l] - exact_miss) / exact_miss);
      if (x[l] > 17.0f) CHECK(m[l] == 1.0f);
    }
  }
  CHECK(worst_exp < 3e-7);  // ≈ 2.5 float ulp
  CHECK(worst_miss < 3e-7);
  x[0] = 0;
  float m[kSpanLanes];
  store_lanes(soft_miss(lanes_of(x)), m);
  CHECK(m[0] == 0.0f);
}

TEST_CASE("span kernels agree with the scalar per-pixel functions") {
  const int width = 96, height = 80;
  std::mt19937 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const RandomFace f = random_face(rng, width, height);
    const Eigen::Vector3f z(0.1f, -0.3f, 0.25f);
    for (int row = 0; row < height; row += 3) {
      for (int col = 0; col < width; col += kSpanLanes) {
        // Depth test against a buffer that already holds depth 0 (face 7) in its even lanes.
        float nearest[kSpanLanes];
        int winner[kSpanLanes];
        for (int l = 0; l < kSpanLanes; ++l) {
          nearest[l] = l % 2 == 0 ? 0.0f : kInitialDepth;
          winner[l] = l % 2 == 0 ? 7 : -1;
        }
        const int lanes = 11;
        span_depth_test(f.planes, z, 3, col, row, lanes, nearest, winner);
        SpanSoftTerms soft;
        span_soft_terms(f.planes, f.v, f.edges, kSoftSharpness, col, row, width, height, soft);
        for (int l = 0; l < kSpanLanes; ++l) {
          const Eigen::Vector3f b = f.planes.at(col + l, row);
          const bool inside = b.minCoeff() >= 0;
          const float depth = b.dot(z);
          const float before = l % 2 == 0 ? 0.0f : kInitialDepth;
          // Lanes right on an edge may round either way; skip the ones within float noise.
          const bool clear = std::abs(b.minCoeff()) > 1e-5f && std::abs(depth - before) > 1e-5f;
          if (clear) {
            const bool wins = l < lanes && inside && depth > before;
            CHECK(winner[l] == (wins ? 3 : (l % 2 == 0 ? 7 : -1)));
            if (wins) CHECK(nearest[l] == doctest::Approx(depth).epsilon(1e-5));
          }
          if (std::abs(b.minCoeff()) > 1e-5f) CHECK((soft.inside[l] != 0) == inside);
          int feature;
          float t;
          const float d2 = boundary_distance2(pixel_center_ndc(col + l, row, width, height), f.v,
                                              f.edges, feature, t);
          const float miss = render::soft_miss(kSoftSharpness * d2);
          CHECK(soft.miss[l] == doctest::Approx(miss).epsilon(1e-5));
          if (soft.feature[l] == feature && feature >= 3) {
            CHECK(soft.t[l] == doctest::Approx(t).epsilon(1e-5));
          }
        }
      }
    }
  }
}
