#include "core/pseudogt/visibility_agreement.h"

#include <Eigen/Geometry>
#include <cstdio>

#include "geometry/error.h"

namespace meshinv::pseudogt {

std::string VisibilityAgreement::summary() const {
  char line[256];
  std::snprintf(line, sizeof line,
                "agreement %.4f (%.4f beyond the footprint) over %d texels: %d both, %d neither, "
                "%d Embree only, %d gradient "
                "only (%d footprint, %d silhouette, %d other)",
                agreement(), agreement_beyond_footprint(), covered, both, neither, embree_only,
                gradient_only, footprint, silhouette, other);
  return line;
}

VisibilityAgreement compare_visibility(const std::vector<unsigned char>& embree,
                                       const std::vector<unsigned char>& gradient,
                                       const UvAtlasSamples& atlas, const MeshArrays& mesh,
                                       const MatrixX3fR& ndc) {
  const int w = atlas.width, h = atlas.height;
  if (embree.size() != size_t(w) * h || gradient.size() != embree.size()) {
    throw Error("visibility comparison: masks of different sizes");
  }
  // Per texel: covered, and whether any of its faces is at a grazing angle.
  std::vector<unsigned char> covered(embree.size(), 0), grazing(embree.size(), 0);
  for (size_t i = 0; i < atlas.texel.size(); ++i) {
    const int f = atlas.face[i];
    const Eigen::Vector3f a = ndc.row(mesh.faces(f, 0)), b = ndc.row(mesh.faces(f, 1)),
                          c = ndc.row(mesh.faces(f, 2));
    const Eigen::Vector3f n = (b - a).cross(c - a);
    const size_t t = size_t(atlas.texel[i]);
    covered[t] = 1;
    if (std::abs(n.z()) < kGrazingNormalZ * n.norm()) grazing[t] = 1;
  }
  VisibilityAgreement result;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const size_t t = size_t(y) * w + x;
      if (!covered[t]) continue;
      ++result.covered;
      if (embree[t] && gradient[t]) {
        ++result.both;
      } else if (!embree[t] && !gradient[t]) {
        ++result.neither;
      } else {
        bool next_to_seen = false;
        if (gradient[t]) {
          ++result.gradient_only;
          // u wraps (the renderer's texture lookup does), v does not.
          for (int dy = -1; dy <= 1; ++dy) {
            for (int dx = -1; dx <= 1; ++dx) {
              const int yy = y + dy, xx = (x + dx + w) % w;
              if (yy >= 0 && yy < h && embree[size_t(yy) * w + xx]) next_to_seen = true;
            }
          }
        } else {
          ++result.embree_only;
        }
        if (next_to_seen) {
          ++result.footprint;
        } else if (grazing[t]) {
          ++result.silhouette;
        } else {
          ++result.other;
        }
      }
    }
  }
  return result;
}

}  // namespace meshinv::pseudogt
