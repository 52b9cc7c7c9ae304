#include "geometry/uv_atlas.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "geometry/error.h"

namespace meshinv {
namespace {

// Texel-space position (column and row coordinates of texel centres) of a UV.
Eigen::Vector2d texel_position(const Eigen::Vector2f& uv, int width, int height, TexelRows rows) {
  const double x = double(uv.x()) * width - 0.5;
  const double y = rows == TexelRows::pixel_centers ? (1.0 - double(uv.y())) * height - 0.5
                                                    : (1.0 - double(uv.y())) * (height - 1);
  return {x, y};
}

struct Sample {
  int texel, face;
  Eigen::Vector3f weights;
};

}  // namespace

Eigen::Vector2f texel_center_uv(int col, int row, int width, int height, TexelRows rows) {
  const float u = (float(col) + 0.5f) / float(width);
  const float v = rows == TexelRows::pixel_centers ? 1.0f - (float(row) + 0.5f) / float(height)
                                                   : 1.0f - float(row) / float(height - 1);
  return {u, v};
}

UvAtlasSamples rasterize_uv_atlas(const MeshArrays& mesh, int width, int height, TexelRows rows) {
  if (width < 2 || height < 2) {
    throw Error("UV atlas: texture size " + std::to_string(width) + "×" + std::to_string(height) +
                " is below 2×2");
  }
  std::vector<Sample> found;
  for (Eigen::Index f = 0; f < mesh.faces.rows(); ++f) {
    Eigen::Vector2d p[3];
    for (int k = 0; k < 3; ++k) {
      p[k] = texel_position(mesh.uvs.row(mesh.face_uvs(f, k)).transpose(), width, height, rows);
    }
    const double area2 =
        (p[1] - p[0]).x() * (p[2] - p[0]).y() - (p[1] - p[0]).y() * (p[2] - p[0]).x();
    if (!(std::abs(area2) > 1e-12)) continue;  // also skips NaN UVs
    const double x_min = std::min({p[0].x(), p[1].x(), p[2].x()});
    const double x_max = std::max({p[0].x(), p[1].x(), p[2].x()});
    const double y_min = std::min({p[0].y(), p[1].y(), p[2].y()});
    const double y_max = std::max({p[0].y(), p[1].y(), p[2].y()});
    const int col0 = std::max(0, int(std::ceil(x_min))),
              col1 = std::min(width - 1, int(std::floor(x_max)));
    const int row0 = std::max(0, int(std::ceil(y_min))),
              row1 = std::min(height - 1, int(std::floor(y_max)));
    // A texel centre on an edge (to rounding) belongs to the faces on both sides: no texel falls
    // between two faces of a chart.
    const double slack = 1e-9 * std::abs(area2);
    for (int row = row0; row <= row1; ++row) {
      for (int col = col0; col <= col1; ++col) {
        const Eigen::Vector2d q(col, row);
        double w[3];
        for (int k = 0; k < 3; ++k) {
          const Eigen::Vector2d& a = p[(k + 1) % 3];
          const Eigen::Vector2d& b = p[(k + 2) % 3];
          w[k] = ((b - a).x() * (q - a).y() - (b - a).y() * (q - a).x()) / area2;
        }
        if (w[0] * std::abs(area2) < -slack || w[1] * std::abs(area2) < -slack ||
            w[2] * std::abs(area2) < -slack) {
          continue;
        }
        found.push_back(
            {row * width + col, int(f), Eigen::Vector3f(float(w[0]), float(w[1]), float(w[2]))});
      }
    }
  }
  std::stable_sort(found.begin(), found.end(),
                   [](const Sample& a, const Sample& b) { return a.texel < b.texel; });
  UvAtlasSamples samples;
  samples.width = width;
  samples.height = height;
  samples.texel.reserve(found.size());
  samples.face.reserve(found.size());
  samples.barycentrics.reserve(found.size());
  for (size_t i = 0; i < found.size(); ++i) {
    if (i == 0 || found[i].texel != found[i - 1].texel) ++samples.covered_texels;
    samples.texel.push_back(found[i].texel);
    samples.face.push_back(found[i].face);
    samples.barycentrics.push_back(found[i].weights);
  }
  return samples;
}

MatrixX3fR sample_points(const UvAtlasSamples& samples, const MatrixX3iR& faces,
                         const MatrixX3fR& vertices) {
  MatrixX3fR points(Eigen::Index(samples.face.size()), 3);
  for (size_t i = 0; i < samples.face.size(); ++i) {
    const int f = samples.face[i];
    const Eigen::Vector3f& w = samples.barycentrics[i];
    points.row(Eigen::Index(i)) = w.x() * vertices.row(faces(f, 0)) +
                                  w.y() * vertices.row(faces(f, 1)) +
                                  w.z() * vertices.row(faces(f, 2));
  }
  return points;
}

}  // namespace meshinv
