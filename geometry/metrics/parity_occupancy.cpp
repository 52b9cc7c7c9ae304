#include "geometry/metrics/parity_occupancy.h"

#include <algorithm>
#include <cmath>

namespace meshinv::metrics {
namespace {

// Grid lines sit this fraction of a cell off the centres (differently in the two directions), so
// that a line through a vertex or along an edge of a regular mesh (which would count a crossing
// twice or not at all) needs a coincidence of measure zero.
constexpr double kLineOffsetU = 1.3e-6, kLineOffsetV = 0.7e-6;

// Per grid line along `axis` (index p·N + q over the other two axes u, v), the sorted positions
// along `axis` where the line crosses a triangle.
std::vector<std::vector<double>> crossings(const MatrixX3fR& vertices, const MatrixX3iR& faces,
                                           const Eigen::Vector3d& low, const Eigen::Vector3d& step,
                                           int n, int axis) {
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  std::vector<std::vector<double>> hits(size_t(n) * size_t(n));
  for (Eigen::Index f = 0; f < faces.rows(); ++f) {
    Eigen::Vector3d c[3];
    for (int k = 0; k < 3; ++k) c[k] = vertices.row(faces(f, k)).cast<double>().transpose();
    const double area =
        (c[1][u] - c[0][u]) * (c[2][v] - c[0][v]) - (c[2][u] - c[0][u]) * (c[1][v] - c[0][v]);
    if (!(std::abs(area) > 0)) continue;  // edge-on to the lines (or degenerate)
    const double u_min = std::min({c[0][u], c[1][u], c[2][u]});
    const double u_max = std::max({c[0][u], c[1][u], c[2][u]});
    const double v_min = std::min({c[0][v], c[1][v], c[2][v]});
    const double v_max = std::max({c[0][v], c[1][v], c[2][v]});
    const int p0 = std::max(0, int(std::ceil((u_min - low[u]) / step[u] - 0.5 - kLineOffsetU)));
    const int p1 =
        std::min(n - 1, int(std::floor((u_max - low[u]) / step[u] - 0.5 - kLineOffsetU)));
    const int q0 = std::max(0, int(std::ceil((v_min - low[v]) / step[v] - 0.5 - kLineOffsetV)));
    const int q1 =
        std::min(n - 1, int(std::floor((v_max - low[v]) / step[v] - 0.5 - kLineOffsetV)));
    for (int p = p0; p <= p1; ++p) {
      const double pu = low[u] + (p + 0.5 + kLineOffsetU) * step[u];
      for (int q = q0; q <= q1; ++q) {
        const double pv = low[v] + (q + 0.5 + kLineOffsetV) * step[v];
        // Barycentric weights of the line's (u, v) in the projected triangle.
        double w[3];
        for (int k = 0; k < 3; ++k) {
          const Eigen::Vector3d& a = c[(k + 1) % 3];
          const Eigen::Vector3d& b = c[(k + 2) % 3];
          w[k] = ((a[u] - pu) * (b[v] - pv) - (b[u] - pu) * (a[v] - pv)) / area;
        }
        if (w[0] < 0 || w[1] < 0 || w[2] < 0) continue;
        hits[size_t(p) * size_t(n) + size_t(q)].push_back(w[0] * c[0][axis] + w[1] * c[1][axis] +
                                                          w[2] * c[2][axis]);
      }
    }
  }
  for (std::vector<double>& line : hits) std::sort(line.begin(), line.end());
  return hits;
}

}  // namespace

std::vector<std::uint8_t> parity_vote_occupancy(const MatrixX3fR& vertices, const MatrixX3iR& faces,
                                                const Eigen::Vector3d& low,
                                                const Eigen::Vector3d& step, int resolution) {
  const int n = resolution;
  std::vector<std::uint8_t> votes(size_t(n) * size_t(n) * size_t(n), 0);
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const std::vector<std::vector<double>> hits = crossings(vertices, faces, low, step, n, axis);
    for (int p = 0; p < n; ++p) {
      for (int q = 0; q < n; ++q) {
        const std::vector<double>& line = hits[size_t(p) * size_t(n) + size_t(q)];
        size_t before = 0;  // crossings below the current centre
        for (int i = 0; i < n; ++i) {
          const double centre = low[axis] + (i + 0.5) * step[axis];
          while (before < line.size() && line[before] < centre) ++before;
          if (before % 2 == 0) continue;
          int index[3];
          index[axis] = i, index[u] = p, index[v] = q;
          ++votes[(size_t(index[0]) * size_t(n) + size_t(index[1])) * size_t(n) + size_t(index[2])];
        }
      }
    }
  }
  for (std::uint8_t& vote : votes) vote = vote >= 2 ? 1 : 0;
  return votes;
}

}  // namespace meshinv::metrics
