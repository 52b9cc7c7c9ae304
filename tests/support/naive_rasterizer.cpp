#include "tests/support/naive_rasterizer.h"

#include <cmath>

#include "core/render/render_settings.h"
#include "core/render/triangle_math.h"
#include "geometry/camera.h"
#include "geometry/map_sampling.h"

namespace meshinv::test {

using render::Vec2;

NaiveRender naive_render(const MatrixX3fR& ndc, const MeshArrays& mesh, const PlanarMap& texture,
                         int width, int height, bool keep_soft_faces) {
  NaiveRender out{Image(width, height, texture.channels),
                  Image(width, height, 1),
                  Image(width, height, 1),
                  std::vector<int>(size_t(width) * size_t(height), -1),
                  {},
                  std::vector<char>(size_t(width) * size_t(height), 0)};
  if (keep_soft_faces) out.soft_faces.resize(size_t(width) * size_t(height));
  const Eigen::Index n_faces = mesh.faces.rows();
  const auto face_count = static_cast<size_t>(n_faces);
  std::vector<std::array<Vec2, 3>> xy(face_count);
  std::vector<float> area(face_count);
  std::vector<char> usable(face_count);
  std::vector<render::BarycentricPlanes> planes(face_count);
  for (Eigen::Index f = 0; f < n_faces; ++f) {
    bool finite = true;
    for (int k = 0; k < 3; ++k) {
      const auto p = ndc.row(mesh.faces(f, k));
      xy[size_t(f)][size_t(k)] = Vec2(p(0), p(1));
      finite = finite && p.allFinite();
    }
    area[size_t(f)] = render::doubled_area(xy[size_t(f)][0], xy[size_t(f)][1], xy[size_t(f)][2]);
    usable[size_t(f)] = finite && std::abs(area[size_t(f)]) > 1e-12f;
    if (usable[size_t(f)]) {
      planes[size_t(f)] = render::barycentric_planes(xy[size_t(f)], area[size_t(f)], width, height);
    }
  }
  const float grow = render::kSoftBoxExpansion;
  for (int row = 0; row < height; ++row) {
    for (int col = 0; col < width; ++col) {
      const size_t pixel = size_t(row) * size_t(width) + size_t(col);
      const Vec2 p = pixel_center_ndc(col, row, width, height);
      float depth = render::kInitialDepth;
      Eigen::Vector3f best_w = Eigen::Vector3f::Zero();
      for (Eigen::Index f = 0; f < n_faces; ++f) {
        if (!usable[size_t(f)] || area[size_t(f)] <= 0) continue;
        const Eigen::Vector3f w = planes[size_t(f)].at(col, row);
        if (w.minCoeff() < 0) continue;
        float z = 0;
        for (int k = 0; k < 3; ++k) z += w[k] * ndc(mesh.faces(f, k), 2);
        if (z > depth) depth = z, out.face[pixel] = int(f), best_w = w;
      }
      const int f = out.face[pixel];
      if (f >= 0) {
        Eigen::Vector2f uv = Eigen::Vector2f::Zero();
        for (int k = 0; k < 3; ++k) uv += best_w[k] * mesh.uvs.row(mesh.face_uvs(f, k)).transpose();
        sample_bilinear(texture, bilinear_tap(uv.x(), uv.y(), texture.width, texture.height),
                        &out.image.pixels[pixel * size_t(texture.channels)]);
        out.hard_mask.pixels[pixel] = 1;
        out.soft_mask.pixels[pixel] = 1;
        continue;
      }
      double outside = 1;
      int count = 0;
      for (Eigen::Index g = 0; g < n_faces && count < render::kSoftMaxFaces; ++g) {
        if (!usable[size_t(g)]) continue;
        const auto& v = xy[size_t(g)];
        const Vec2 lo = v[0].cwiseMin(v[1]).cwiseMin(v[2]), hi = v[0].cwiseMax(v[1]).cwiseMax(v[2]);
        if (p.x() < lo.x() - grow || p.x() > hi.x() + grow || p.y() < lo.y() - grow ||
            p.y() > hi.y() + grow) {
          continue;
        }
        ++count;
        if (keep_soft_faces) out.soft_faces[pixel].push_back(int(g));
        if (planes[size_t(g)].at(col, row).minCoeff() >= 0) {
          outside = 0;
          out.soft_inside[pixel] = 1;
          break;
        }
        int feature;
        float t;
        outside *= -std::expm1(-double(render::kSoftSharpness) *
                               render::boundary_distance2(p, v, feature, t));
      }
      out.soft_mask.pixels[pixel] = float(1 - outside);
    }
  }
  return out;
}

}  // namespace meshinv::test
