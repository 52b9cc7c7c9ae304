#include "geometry/assets/texture_atlas.h"

#include <doctest/doctest.h>

#include <random>

#include "geometry/error.h"

using namespace meshinv;

namespace {

Image random_image(int width, int height, std::mt19937& rng) {
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  Image image(width, height, 3);
  for (float& v : image.pixels) v = unit(rng);
  return image;
}

// UVs at the texel centres of a width × height texture, in the renderer's convention (column
// u·W − 0.5, row (1 − v)·(H − 1)), over `tiles` repetitions in u.
std::vector<Eigen::Vector2f> texel_uvs(int width, int height, int tiles = 1) {
  std::vector<Eigen::Vector2f> uvs;
  for (int row = 0; row < height; ++row) {
    for (int col = 0; col < tiles * width; ++col) {
      uvs.emplace_back((float(col) + 0.5f) / float(width), 1.0f - float(row) / float(height - 1));
    }
  }
  return uvs;
}

}  // namespace

TEST_CASE("texture atlas: one texture with UVs in [0, 1] is kept as it is") {
  std::mt19937 rng(1);
  const Image texture = random_image(16, 8, rng);
  AtlasPart part;
  part.texture = &texture;
  part.uvs = texel_uvs(16, 8);
  const TextureAtlas atlas = bake_texture_atlas({part});
  CHECK(atlas.image.width == 16);
  CHECK(atlas.image.height == 8);
  CHECK(atlas.image.pixels == texture.pixels);
  CHECK(atlas.uvs[0] == part.uvs);
}

TEST_CASE("texture atlas: textures, a tiled texture and flat colours keep their colours") {
  std::mt19937 rng(2);
  const Image wide = random_image(32, 16, rng), tile = random_image(8, 8, rng),
              small = random_image(4, 4, rng);
  std::vector<AtlasPart> parts(4);
  parts[0].texture = &wide;
  parts[0].uvs = texel_uvs(32, 16);
  parts[1].texture = &tile;
  parts[1].uvs = texel_uvs(8, 8, 2);  // u in (0, 2): the texture twice
  parts[2].colour = {0.2f, 0.5f, 0.9f};
  parts[2].uvs = {{0.1f, 0.2f}, {0.7f, 0.3f}, {0.4f, 0.9f}};
  parts[3].texture = &small;  // a texture whose UVs stay in a sub-box
  parts[3].uvs = {{0.125f, 1.0f}, {0.875f, 1.0f}, {0.125f, 0.0f}};
  const TextureAtlas atlas = bake_texture_atlas(parts);
  REQUIRE(atlas.uvs.size() == parts.size());
  CHECK(atlas.image.channels == 3);
  CHECK(atlas.image.width <= 2048);
  for (size_t p = 0; p < parts.size(); ++p) {
    REQUIRE(atlas.uvs[p].size() == parts[p].uvs.size());
    float worst = 0;
    for (size_t i = 0; i < parts[p].uvs.size(); ++i) {
      const Eigen::Vector2f& uv = parts[p].uvs[i];
      const Eigen::Vector3f before = parts[p].texture != nullptr
                                         ? sample_texture(*parts[p].texture, uv.x(), uv.y())
                                         : parts[p].colour;
      const Eigen::Vector3f after =
          sample_texture(atlas.image, atlas.uvs[p][i].x(), atlas.uvs[p][i].y());
      worst = std::max(worst, (before - after).cwiseAbs().maxCoeff());
    }
    INFO("part " << p);
    // Texel centres of unscaled regions land on texel centres of the atlas: equal up to
    // rounding of the affine UV map.
    CHECK(worst < 1e-3f);
  }
}

TEST_CASE("texture atlas: regions shrink to fit the maximum side") {
  std::mt19937 rng(3);
  const Image texture = random_image(64, 64, rng);
  std::vector<AtlasPart> parts(3);
  for (AtlasPart& part : parts) {
    part.texture = &texture;
    part.uvs = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
  }
  const TextureAtlas atlas = bake_texture_atlas(parts, 64);
  CHECK(atlas.image.width <= 64);
  CHECK(atlas.image.height <= 64);
  for (const auto& uvs : atlas.uvs) {
    for (const Eigen::Vector2f& uv : uvs) {
      CHECK(uv.x() >= 0);
      CHECK(uv.x() <= 1);
      CHECK(uv.y() >= 0);
      CHECK(uv.y() <= 1);
    }
  }
  CHECK_THROWS_AS(bake_texture_atlas({}), Error);
}
