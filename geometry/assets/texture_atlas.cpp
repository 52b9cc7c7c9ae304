#include "geometry/assets/texture_atlas.h"

#include <algorithm>
#include <cmath>

#include "geometry/bilinear.h"
#include "geometry/error.h"

namespace meshinv {
namespace {

// Regions of tiled textures are capped at this many texels per side before any atlas scaling.
constexpr int kMaxRegionSide = 2048;

struct Region {
  int x = 0, y = 0, width = 0, height = 0;  // interior, in atlas texels (row 0 at the top)
  Eigen::Vector2f uv_min{0, 0}, uv_max{1, 1};
};

float wrap_unit(float t) { return t >= 0.0f && t <= 1.0f ? t : t - std::floor(t); }

bool within_unit_square(const std::vector<Eigen::Vector2f>& uvs) {
  return std::all_of(uvs.begin(), uvs.end(), [](const Eigen::Vector2f& uv) {
    return uv.x() >= 0 && uv.x() <= 1 && uv.y() >= 0 && uv.y() <= 1;
  });
}

Image rgb_of(const Image& image) {
  Image rgb(image.width, image.height, 3);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      for (int c = 0; c < 3; ++c) rgb.at(x, y, c) = image.at(x, y, std::min(c, image.channels - 1));
    }
  }
  return rgb;
}

// Region sizes before scaling: a flat colour gets a patch; a texture the texels its UVs reach,
// the UV box widened to whole texels (columns between pixel edges, rows between pixel centres, as
// bilinear.h samples them) so that at scale 1 every texel is copied, not resampled.
std::vector<Region> natural_regions(const std::vector<AtlasPart>& parts) {
  std::vector<Region> regions(parts.size());
  for (size_t p = 0; p < parts.size(); ++p) {
    Region& r = regions[p];
    if (parts[p].texture == nullptr || parts[p].uvs.empty()) {
      r.width = r.height = kColourPatchSide;
      continue;
    }
    Eigen::Vector2f low = parts[p].uvs.front(), high = low;
    for (const Eigen::Vector2f& uv : parts[p].uvs) {
      low = low.cwiseMin(uv);
      high = high.cwiseMax(uv);
    }
    const double columns = parts[p].texture->width;
    const double rows = std::max(1, parts[p].texture->height - 1);
    double c0 = std::floor(double(low.x()) * columns), c1 = std::ceil(double(high.x()) * columns);
    c1 = std::max(c1, c0 + kColourPatchSide);
    double r0 = std::floor((1.0 - double(high.y())) * rows);
    double r1 = std::ceil((1.0 - double(low.y())) * rows);
    r1 = std::max(r1, r0 + kColourPatchSide - 1);
    r.width = int(std::min<double>(c1 - c0, kMaxRegionSide));
    r.height = int(std::min<double>(r1 - r0 + 1, kMaxRegionSide));
    r.uv_min = Eigen::Vector2f(float(c0 / columns), float(1.0 - r1 / rows));
    r.uv_max = Eigen::Vector2f(float(c1 / columns), float(1.0 - r0 / rows));
  }
  return regions;
}

// Shelf packing, tallest first, into rows of `side` texels; returns the height used, or −1 if a
// region is wider than the atlas.
int pack(std::vector<Region>& regions, int side) {
  std::vector<size_t> order(regions.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return regions[a].height > regions[b].height; });
  int x = 0, y = 0, shelf = 0;
  for (const size_t i : order) {
    Region& r = regions[i];
    const int w = r.width + 2 * kAtlasGutter, h = r.height + 2 * kAtlasGutter;
    if (w > side) return -1;
    if (x + w > side) {
      x = 0;
      y += shelf;
      shelf = 0;
    }
    r.x = x + kAtlasGutter;
    r.y = y + kAtlasGutter;
    x += w;
    shelf = std::max(shelf, h);
  }
  return y + shelf;
}

void bake_region(const AtlasPart& part, const Region& r, Image& atlas) {
  const Eigen::Vector2f extent = r.uv_max - r.uv_min;
  for (int row = r.y - kAtlasGutter; row < r.y + r.height + kAtlasGutter; ++row) {
    for (int col = r.x - kAtlasGutter; col < r.x + r.width + kAtlasGutter; ++col) {
      Eigen::Vector3f colour = part.colour;
      if (part.texture != nullptr) {
        // The gutter repeats the region's edge texels.
        const int k = std::clamp(col, r.x, r.x + r.width - 1) - r.x;
        const int j = std::clamp(row, r.y, r.y + r.height - 1) - r.y;
        const float u = r.uv_min.x() + (float(k) + 0.5f) / float(r.width) * extent.x();
        const float v = r.uv_max.y() - float(j) / float(r.height - 1) * extent.y();
        colour = sample_texture(*part.texture, u, v);
      }
      for (int c = 0; c < 3; ++c) atlas.at(col, row, c) = colour[c];
    }
  }
}

}  // namespace

Eigen::Vector3f sample_texture(const Image& image, float u, float v) {
  const BilinearTap t = bilinear_tap(wrap_unit(u), wrap_unit(v), image.width, image.height);
  const int y1 = image.height == 1 ? t.y0 : t.y1;
  Eigen::Vector3f colour;
  for (int c = 0; c < 3; ++c) {
    const int ch = std::min(c, image.channels - 1);
    colour[c] = (1 - t.wx) * (1 - t.wy) * image.at(t.x0, t.y0, ch) +
                t.wx * (1 - t.wy) * image.at(t.x1, t.y0, ch) +
                (1 - t.wx) * t.wy * image.at(t.x0, y1, ch) + t.wx * t.wy * image.at(t.x1, y1, ch);
  }
  return colour;
}

TextureAtlas bake_texture_atlas(const std::vector<AtlasPart>& parts, int max_side) {
  if (parts.empty()) throw Error("texture atlas: no materials to bake");
  TextureAtlas atlas;
  if (parts.size() == 1 && parts[0].texture != nullptr && within_unit_square(parts[0].uvs)) {
    atlas.image = rgb_of(*parts[0].texture);
    atlas.uvs = {parts[0].uvs};
    return atlas;
  }
  const std::vector<Region> natural = natural_regions(parts);
  double area = 0;
  for (const Region& r : natural) {
    area += double(r.width + 2 * kAtlasGutter) * double(r.height + 2 * kAtlasGutter);
  }
  // Square-ish atlas: the smallest side (growing by 1/4 from the area's square root) that holds
  // every region at full resolution; past max_side the regions shrink (resampled) until they fit.
  std::vector<Region> regions = natural;
  int side = std::max(16, int(std::ceil(std::sqrt(area))));
  int height = -1;
  for (;; side = std::min(max_side, side + side / 4 + 1)) {
    side = std::min(side, max_side);
    height = pack(regions, side);
    if ((height >= 0 && height <= side) || side == max_side) break;
  }
  double scale = 1.0;
  for (int attempt = 0; attempt < 64 && (height < 0 || height > side); ++attempt) {
    scale *= 0.9;
    regions = natural;
    for (size_t p = 0; p < regions.size(); ++p) {
      Region& r = regions[p];
      if (parts[p].texture == nullptr) continue;
      r.width = std::max(kColourPatchSide, int(std::floor(r.width * scale)));
      r.height = std::max(kColourPatchSide, int(std::floor(r.height * scale)));
    }
    height = pack(regions, side);
  }
  if (height < 0 || height > side) {
    throw Error("texture atlas: " + std::to_string(parts.size()) + " materials do not fit into " +
                std::to_string(max_side) + "x" + std::to_string(max_side) + " texels");
  }
  atlas.image = Image(side, height, 3);
  atlas.uvs.resize(parts.size());
  const float width_f = float(side), rows_f = float(std::max(1, height - 1));
  for (size_t p = 0; p < parts.size(); ++p) {
    const Region& r = regions[p];
    bake_region(parts[p], r, atlas.image);
    const Eigen::Vector2f extent = r.uv_max - r.uv_min;
    atlas.uvs[p].reserve(parts[p].uvs.size());
    for (const Eigen::Vector2f& uv : parts[p].uvs) {
      float column = float(r.x) + 0.5f * float(r.width);  // flat colour: the patch's centre
      float row = float(r.y) + 0.5f * float(r.height - 1);
      if (parts[p].texture != nullptr) {
        const float s = extent.x() > 0 ? (uv.x() - r.uv_min.x()) / extent.x() : 0.5f;
        const float t = extent.y() > 0 ? (r.uv_max.y() - uv.y()) / extent.y() : 0.5f;
        column = float(r.x) + s * float(r.width);
        row = float(r.y) + t * float(r.height - 1);
      }
      atlas.uvs[p].emplace_back(column / width_f, 1.0f - row / rows_f);
    }
  }
  return atlas;
}

}  // namespace meshinv
