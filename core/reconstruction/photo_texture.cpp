#include "core/reconstruction/photo_texture.h"

#include <algorithm>
#include <vector>

#include "core/reconstruction/photo_texture_fill.h"
#include "geometry/bilinear.h"
#include "geometry/error.h"
#include "geometry/uv_atlas.h"

namespace meshinv::reconstruction {
namespace {

float smoothstep(float x) {
  x = std::clamp(x, 0.0f, 1.0f);
  return x * x * (3 - 2 * x);
}

Eigen::Array3f texel(const PlanarMap& map, int index) {
  const Eigen::Index plane = map.plane_size();
  return {map.values[index], map.values[plane + index], map.values[2 * plane + index]};
}

void set_texel(PlanarMap& map, int index, const Eigen::Array3f& colour) {
  const Eigen::Index plane = map.plane_size();
  for (int c = 0; c < 3; ++c) map.values[c * plane + index] = colour[c];
}

// `weight` (per texel, > 0 inside a region) times a feather: a smoothstep of the distance to the
// region's border over kFeatherFraction of the width (uncovered texels are no border).
void feather_weights(std::vector<float>& weight, const std::vector<unsigned char>& covered,
                     int size) {
  std::vector<unsigned char> inside(covered.size());
  for (size_t t = 0; t < covered.size(); ++t) inside[t] = weight[t] > 0.0f || !covered[t];
  const float feather = std::max(1.0f, kFeatherFraction * float(size));
  const std::vector<float> distance = distance_to_outside(inside, size, size, feather);
  for (size_t t = 0; t < weight.size(); ++t) weight[t] *= smoothstep(distance[t] / feather);
}

// Per texel, feathered: `seen`, the weight of the photo's own colour against the mirror texel's,
// from the viewing angle (0 at grazing views); `filled`, its weight against the generated fill,
// from the projection alone (a grazing view of the photo beats the generator's guess).
struct PhotoWeights {
  std::vector<float> seen, filled;
};

PhotoWeights photo_weights(const ProjectedTexture& projected,
                           const std::vector<unsigned char>& covered, int size) {
  PhotoWeights w{std::vector<float>(covered.size(), 0.0f),
                 std::vector<float>(covered.size(), 0.0f)};
  for (size_t t = 0; t < covered.size(); ++t) {
    if (!(projected.texture.pixels[4 * t + 3] > 0.0f) || !covered[t]) continue;
    w.seen[t] =
        smoothstep((projected.facing[t] - kGrazingCosine) / (kFullViewCosine - kGrazingCosine));
    w.filled[t] = 1.0f;
  }
  feather_weights(w.seen, covered, size);
  feather_weights(w.filled, covered, size);
  return w;
}

// The transfer from the generated to the photo's colours on the texels seen at half weight or
// more; nullopt when there are none.
std::optional<ColourTransfer> colour_match(const PlanarMap& generated, const PlanarMap& photo,
                                           const std::vector<float>& seen) {
  std::vector<Eigen::Array3f> source, target;
  std::vector<float> weights;
  for (size_t t = 0; t < seen.size(); ++t) {
    if (seen[t] < 0.5f) continue;
    source.push_back(texel(generated, int(t)));
    target.push_back(texel(photo, int(t)));
    weights.push_back(seen[t]);
  }
  if (weights.empty()) return std::nullopt;
  return match_colour_statistics(source, target, weights);
}

// Why no texel is seen, for the warning.
std::string unseen_reason(const ProjectedTexture& projected) {
  if (projected.visible_texels == 0) return "the final camera sees none of the mesh's surface";
  if (projected.filled_texels == 0) {
    return "none of the " + std::to_string(projected.visible_texels) +
           " texels the final camera sees falls inside the photo's mask";
  }
  return "the final camera sees the mesh inside the mask only at grazing angles";
}

PhotoTexture generated_fallback(PlanarMap generated, const std::vector<unsigned char>& covered,
                                int covered_texels, const std::string& reason) {
  PhotoTexture out;
  out.sources = Image(generated.width, generated.height, 3);
  for (size_t t = 0; t < covered.size(); ++t) out.sources.pixels[3 * t] = covered[t] ? 1.0f : 0.0f;
  out.texture = std::move(generated);
  out.summary.written = TextureSource::generated;
  out.summary.size = out.texture.width;
  out.summary.covered_texels = covered_texels;
  out.summary.warning = "texture: " + reason + "; mesh.png is the method's generated texture";
  return out;
}

void check(const PhotoTextureInput& input, int size) {
  if (!input.template_mesh || !input.photo || !input.mask || !input.generated) {
    throw Error("photo texture: the mesh, photo, mask or generated texture is missing");
  }
  if (size < 2 || size % 2 != 0) {
    throw Error(
        "the photo texture needs an even texture size of at least 2 (its mirror texels are "
        "exact then), got " +
        std::to_string(size));
  }
  if (input.generated->channels != 3) {
    throw Error("photo texture: the generated texture has " +
                std::to_string(input.generated->channels) + " channels, not 3");
  }
}

}  // namespace

TextureSource parse_texture_source(const std::string& text) {
  if (text == "photo") return TextureSource::photo;
  if (text == "generated") return TextureSource::generated;
  throw Error("texture must be photo or generated, got '" + text + "'");
}

const char* texture_source_name(TextureSource source) {
  return source == TextureSource::photo ? "photo" : "generated";
}

int mirror_texel_column(int column, int width) {
  const int mirrored = width / 2 - 1 - column;
  return mirrored < 0 ? mirrored + width : mirrored;
}

PlanarMap resample_texture(const PlanarMap& texture, int width, int height) {
  PlanarMap out(texture.channels, height, width);
  std::vector<float> sample(size_t(texture.channels));
  for (int row = 0; row < height; ++row) {
    for (int col = 0; col < width; ++col) {
      const Eigen::Vector2f uv =
          texel_center_uv(col, row, width, height, TexelRows::corner_aligned);
      sample_bilinear(texture, bilinear_tap(uv.x(), uv.y(), texture.width, texture.height),
                      sample.data());
      for (int c = 0; c < texture.channels; ++c) out.at(c, row, col) = sample[size_t(c)];
    }
  }
  return out;
}

PhotoTexture photo_texture(const PhotoTextureInput& input, int size) {
  check(input, size);
  TextureProjectionOptions options;
  options.width = options.height = size;
  options.rows = TexelRows::corner_aligned;
  options.quaternion_mode = input.quaternion_mode;
  TextureProjector projector(*input.template_mesh, options);
  const PlanarMap generated = resample_texture(*input.generated, size, size);
  std::vector<unsigned char> covered(size_t(size) * size, 0);
  for (const int t : projector.atlas().texel) covered[size_t(t)] = 1;
  const int covered_texels = projector.atlas().covered_texels;
  if (!input.camera.to_vector().allFinite()) {
    return generated_fallback(generated, covered, covered_texels, "the final camera is not finite");
  }
  const ProjectedTexture projected =
      projector.project(input.vertices, input.camera, *input.photo, *input.mask, input.window);
  const PhotoWeights weights = photo_weights(projected, covered, size);
  const std::vector<float>& seen = weights.seen;
  PlanarMap photo(3, size, size);
  for (size_t t = 0; t < covered.size(); ++t) {
    for (int c = 0; c < 3; ++c)
      photo.values[Eigen::Index(c) * photo.plane_size() + Eigen::Index(t)] =
          2 * projected.texture.pixels[4 * t + size_t(c)] - 1;
  }
  const std::optional<ColourTransfer> transfer = colour_match(generated, photo, seen);
  if (!transfer)
    return generated_fallback(generated, covered, covered_texels, unseen_reason(projected));

  PhotoTexture out;
  out.texture = PlanarMap(3, size, size);
  out.sources = Image(size, size, 3);
  double seen_sum = 0, mirrored_sum = 0, generated_sum = 0;
  for (int row = 0; row < size; ++row) {
    for (int col = 0; col < size; ++col) {
      const int t = row * size + col;
      if (!covered[size_t(t)]) continue;
      const int m = row * size + mirror_texel_column(col, size);
      const float s = seen[size_t(t)], sm = seen[size_t(m)], f = weights.filled[size_t(t)];
      // What the seen and mirrored weights leave goes to the texel's own (grazing) photo colour
      // where it has one, else to the colour-matched generated texture.
      const float w_seen = s + (1 - s) * (1 - sm) * f, w_mirror = (1 - s) * sm;
      const float w_generated = (1 - s) * (1 - sm) * (1 - f);
      const Eigen::Array3f fill = transfer->apply(texel(generated, t)).min(1.0f).max(-1.0f);
      set_texel(out.texture, t,
                w_seen * texel(photo, t) + w_mirror * texel(photo, m) + w_generated * fill);
      out.sources.at(col, row, 0) = w_generated;
      out.sources.at(col, row, 1) = w_seen;
      out.sources.at(col, row, 2) = w_mirror;
      seen_sum += w_seen, mirrored_sum += w_mirror, generated_sum += w_generated;
    }
  }
  dilate_into_unknown(out.texture, covered);
  TextureSummary& summary = out.summary;
  summary.size = size;
  summary.covered_texels = covered_texels;
  const double total = std::max(1.0, seen_sum + mirrored_sum + generated_sum);
  summary.seen = seen_sum / total;
  summary.mirrored = mirrored_sum / total;
  summary.generated = generated_sum / total;
  summary.colour_match = *transfer;
  return out;
}

}  // namespace meshinv::reconstruction
