#include "core/evaluation/novel_views.h"

#include <doctest/doctest.h>

#include <random>

#include "geometry/metrics/masked_psnr.h"
#include "geometry/template_sphere.h"
#include "tests/test_support.h"

using namespace meshinv;
using namespace meshinv::evaluation;

TEST_CASE("novel views of a mesh against itself are perfect, against a changed copy worse") {
  const MeshArrays sphere = extract_mesh_arrays(make_template_sphere(16));
  std::mt19937 rng(3);
  const PlanarMap texture = test::random_map(3, 16, 32, rng);
  NovelViewOptions options;
  options.size = 64;
  const NovelViewComparison same =
      compare_novel_views(sphere, texture, sphere, texture, Eigen::Vector3f::Zero(), options);
  REQUIRE(same.views.size() == 12);
  CHECK(same.views[3].azimuth_degrees == 90);
  CHECK(same.psnr == doctest::Approx(metrics::kMaximumPsnr));
  CHECK(same.ssim == doctest::Approx(1.0));
  CHECK(same.mask_iou == 1.0);
  REQUIRE(same.reconstruction_pictures.size() == 12);
  CHECK(same.reconstruction_pictures[0].width == 64);

  MeshArrays smaller = sphere;
  smaller.vertices *= 0.8f;
  const NovelViewComparison other =
      compare_novel_views(smaller, texture, sphere, texture, Eigen::Vector3f::Zero(), options);
  // Areas scale by 0.64, so the IoU of the concentric discs is about 0.64.
  CHECK(other.mask_iou == doctest::Approx(0.64).epsilon(0.08));
  CHECK(other.psnr < 30);
  CHECK(other.ssim < same.ssim);
}
