#include "core/reconstruction/photo_texture.h"

#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "core/inversion/prepare_photo.h"
#include "core/reconstruction/photo_texture_fill.h"
#include "core/reconstruction/reconstruction_files.h"
#include "core/render/renderer.h"
#include "geometry/bilinear.h"
#include "geometry/error.h"
#include "geometry/metrics/masked_psnr.h"
#include "geometry/template_sphere.h"
#include "geometry/texture_image.h"
#include "geometry/uv_atlas.h"
#include "tests/test_support.h"

using namespace meshinv;
using namespace meshinv::reconstruction;

namespace {

constexpr int kCarRings = 31;  // the cars template (method-reference §1.2)
constexpr int kView = 256;     // the square render inside the wider photo
constexpr int kMargin = 48;    // columns of background on each side: a 352 × 256 photo

const std::string kSamplePhoto = "../../samples/photos/torcs-car4-trb1_0006";

// The car template flattened into a car-like box, still x-symmetric.
Mesh car_shaped_template() {
  Mesh mesh = make_template_sphere(kCarRings);
  MatrixX3fR vertices = extract_mesh_arrays(mesh).vertices;
  vertices.col(0) *= 0.45f;
  vertices.col(1) *= 0.35f;
  vertices.col(2) *= 0.9f;
  set_mesh_vertices(mesh, vertices);
  return mesh;
}

// A three-quarter view from above, as the turntable's second view sees a car.
WeakPerspectiveCamera<float> three_quarter_camera() {
  WeakPerspectiveCamera<float> camera;
  camera.scale = 0.9f;
  camera.tx = 0.03f;
  const Eigen::Quaternionf q = Eigen::AngleAxisf(0.4f, Eigen::Vector3f::UnitX()) *
                               Eigen::AngleAxisf(0.9f, Eigen::Vector3f::UnitY());
  camera.quaternion = Eigen::Vector4f(q.w(), q.x(), q.y(), q.z());
  return camera;
}

render::RenderResult render_view(const Mesh& mesh, const WeakPerspectiveCamera<float>& camera,
                                 const PlanarMap& texture, int size) {
  const MeshArrays arrays = extract_mesh_arrays(mesh);
  render::RenderSettings settings;
  settings.width = settings.height = size;
  settings.soft_silhouette = false;
  settings.threads = 1;
  render::Renderer renderer(settings);
  return renderer.render(project(camera, arrays.vertices), arrays, texture);
}

// A non-square photo: the template textured with a real photograph (the sample car), rendered at
// kView² with `camera` and placed between two grey margins, so that its isotropic NDC frame
// (photo_window) is exactly the render's.
struct WidePhoto {
  Image photo, mask;
};

WidePhoto wide_photo(const Mesh& mesh, const WeakPerspectiveCamera<float>& camera) {
  const PlanarMap texture = texture_from_image(read_image(test::data_path(kSamplePhoto + ".png")));
  const render::RenderResult r = render_view(mesh, camera, texture, kView);
  WidePhoto w{Image(kView + 2 * kMargin, kView, 3), Image(kView + 2 * kMargin, kView, 1)};
  for (float& v : w.photo.pixels) v = 0.5f;
  for (int y = 0; y < kView; ++y) {
    for (int x = 0; x < kView; ++x) {
      const float m = r.hard_mask.at(x, y, 0);
      w.mask.at(x + kMargin, y, 0) = m;
      if (m > 0) {
        for (int c = 0; c < 3; ++c)
          w.photo.at(x + kMargin, y, c) = image_value(r.image.at(x, y, c));
      }
    }
  }
  return w;
}

PlanarMap constant_texture(int size, const Eigen::Array3f& colour) {
  PlanarMap map(3, size, size);
  for (int c = 0; c < 3; ++c)
    map.values.segment(c * map.plane_size(), map.plane_size()).setConstant(colour[c]);
  return map;
}

PhotoTextureInput input_for(const Mesh& mesh, const WeakPerspectiveCamera<float>& camera,
                            const WidePhoto& w, const inversion::PreparedPhoto& prepared,
                            const PlanarMap& generated) {
  PhotoTextureInput input;
  input.template_mesh = &mesh;
  input.vertices = extract_mesh_arrays(mesh).vertices;
  input.camera = camera;
  input.photo = &w.photo;
  input.mask = &w.mask;
  input.window = inversion::crop_window(prepared);
  input.generated = &generated;
  return input;
}

Eigen::Array3f texel_of(const PlanarMap& map, int col, int row) {
  return {map.at(0, row, col), map.at(1, row, col), map.at(2, row, col)};
}

}  // namespace

TEST_CASE("mirror_texel_column is mirror_tex's flip-and-roll") {
  // method-reference §7: a row 0..7 becomes 3,2,1,0,7,6,5,4.
  const int expected[8] = {3, 2, 1, 0, 7, 6, 5, 4};
  for (int c = 0; c < 8; ++c) CHECK(mirror_texel_column(c, 8) == expected[c]);
  for (int c = 0; c < 512; ++c) CHECK(mirror_texel_column(mirror_texel_column(c, 512), 512) == c);
}

TEST_CASE("a texel's mirror texel holds the x-mirror of its surface point on the template") {
  const MeshArrays arrays = extract_mesh_arrays(make_template_sphere(kCarRings));
  constexpr int kSize = 128;
  const UvAtlasSamples atlas = rasterize_uv_atlas(arrays, kSize, kSize, TexelRows::corner_aligned);
  const MatrixX3fR points = sample_points(atlas, arrays.faces, arrays.vertices);
  std::vector<int> first(size_t(kSize) * kSize, -1);
  for (size_t i = 0; i < atlas.texel.size(); ++i) {
    if (first[size_t(atlas.texel[i])] < 0) first[size_t(atlas.texel[i])] = int(i);
  }
  int pairs = 0;
  float worst = 0;
  for (int row = 0; row < kSize; ++row) {
    for (int col = 0; col < kSize; ++col) {
      const int a = first[size_t(row * kSize + col)];
      const int b = first[size_t(row * kSize + mirror_texel_column(col, kSize))];
      if (a < 0 || b < 0) continue;
      const Eigen::Vector3f p = points.row(a), q = points.row(b);
      worst = std::max(worst, (q - Eigen::Vector3f(-p.x(), p.y(), p.z())).norm());
      ++pairs;
    }
  }
  MESSAGE(pairs, " texel pairs, largest distance from the x-mirror ", worst);
  CHECK(pairs > kSize * kSize * 9 / 10);
  CHECK(worst < 1e-5f);
}

TEST_CASE("crop_window places every crop pixel where prepare_photo sampled it in a real photo") {
  const Image photo = read_image(test::data_path(kSamplePhoto + ".png"));
  const Image mask = read_image(test::data_path(kSamplePhoto + "_mask.png"));
  const inversion::PreparedPhoto prepared = inversion::prepare_photo(photo, mask);
  const NdcWindow window = inversion::crop_window(prepared);
  const PlanarMap planes = texture_from_image(photo);
  int compared = 0;
  for (int y = 3; y < prepared.image.height; y += 17) {
    for (int x = 5; x < prepared.image.width; x += 13) {
      const Eigen::Vector2f ndc =
          pixel_center_ndc(x, y, prepared.image.width, prepared.image.height);
      const double px = window.x0 + 0.5 * (ndc.x() + 1) * window.width - 0.5;
      const double py = window.y0 + 0.5 * (1 - ndc.y()) * window.height - 0.5;
      if (px < 0 || py < 0 || px > photo.width - 1 || py > photo.height - 1) continue;
      float sample[3];
      sample_bilinear(planes,
                      bilinear_tap(float((px + 0.5) / photo.width),
                                   float(1 - py / (photo.height - 1)), photo.width, photo.height),
                      sample);
      for (int c = 0; c < 3; ++c)
        CHECK(image_value(sample[c]) == doctest::Approx(prepared.image.at(x, y, c)).epsilon(1e-4));
      ++compared;
    }
  }
  CHECK(compared > 100);
}

TEST_CASE("camera_in_crop and camera_in_photo on a non-square real photo") {
  // The sample photo cut to 256 × 200: its NDC is isotropic, y in [−1, 1], x in [−1.28, 1.28].
  const Image full = read_image(test::data_path(kSamplePhoto + ".png"));
  const Image full_mask = read_image(test::data_path(kSamplePhoto + "_mask.png"));
  constexpr int kTop = 30, kHeight = 200;
  Image photo(full.width, kHeight, 3), mask(full.width, kHeight, 1);
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < full.width; ++x) {
      for (int c = 0; c < 3; ++c) photo.at(x, y, c) = full.at(x, y + kTop, c);
      mask.at(x, y, 0) = full_mask.at(x, y + kTop, 0);
    }
  }
  const inversion::PreparedPhoto prepared = inversion::prepare_photo(photo, mask);
  const NdcWindow frame = inversion::photo_window(photo.width, photo.height);
  CHECK(frame.width == kHeight);
  CHECK(frame.x0 == doctest::Approx((full.width - kHeight) / 2.0));
  WeakPerspectiveCamera<float> camera = three_quarter_camera();
  camera.scale = 0.5f;
  camera.ty = -0.1f;
  const WeakPerspectiveCamera<float> crop = inversion::camera_in_crop(camera, prepared);
  const WeakPerspectiveCamera<float> back = inversion::camera_in_photo(crop, prepared);
  CHECK((back.to_vector() - camera.to_vector()).cwiseAbs().maxCoeff() < 1e-5f);
  // A surface point lands on the same photo pixel through either camera and its window.
  VerticesT<float> points(3, 3);
  points << 0.3f, -0.4f, 0.2f, -0.7f, 0.1f, 0.5f, 0.0f, 0.6f, -0.3f;
  const NdcWindow crop_frame = inversion::crop_window(prepared);
  const auto photo_ndc = project(camera, points), crop_ndc = project(crop, points);
  for (int i = 0; i < 3; ++i) {
    auto pixel = [](const NdcWindow& w, float x, float y) {
      return Eigen::Vector2d(w.x0 + 0.5 * (x + 1) * w.width - 0.5,
                             w.y0 + 0.5 * (1 - y) * w.height - 0.5);
    };
    const Eigen::Vector2d a = pixel(frame, photo_ndc(i, 0), photo_ndc(i, 1));
    const Eigen::Vector2d b = pixel(crop_frame, crop_ndc(i, 0), crop_ndc(i, 1));
    CHECK((a - b).norm() < 1e-3);
  }
}

TEST_CASE("the projector through the crop window takes the photo camera's colours") {
  const Mesh mesh = car_shaped_template();
  const WeakPerspectiveCamera<float> camera = three_quarter_camera();
  const WidePhoto w = wide_photo(mesh, camera);
  const inversion::PreparedPhoto prepared = inversion::prepare_photo(w.photo, w.mask);
  TextureProjectionOptions options;
  options.width = options.height = 128;
  options.rows = TexelRows::corner_aligned;
  TextureProjector projector(mesh, options);
  const MatrixX3fR vertices = projector.mesh().vertices;
  const ProjectedTexture via_photo = projector.project(
      vertices, camera, w.photo, w.mask, inversion::photo_window(w.photo.width, w.photo.height));
  const ProjectedTexture via_crop =
      projector.project(vertices, inversion::camera_in_crop(camera, prepared), w.photo, w.mask,
                        inversion::crop_window(prepared));
  REQUIRE(via_photo.filled_texels > 2000);
  CHECK(std::abs(via_photo.filled_texels - via_crop.filled_texels) < 20);
  float worst = 0;
  for (size_t i = 0; i < via_photo.texture.pixels.size(); i += 4) {
    if (via_photo.texture.pixels[i + 3] == 0 || via_crop.texture.pixels[i + 3] == 0) continue;
    for (int c = 0; c < 3; ++c) {
      worst = std::max(worst,
                       std::abs(via_photo.texture.pixels[i + c] - via_crop.texture.pixels[i + c]));
    }
  }
  CHECK(worst < 1e-3f);
}

TEST_CASE("colour statistics matching recovers a per-channel tint of real photo colours") {
  const Image photo = read_image(test::data_path(kSamplePhoto + ".png"));
  const Image mask = read_image(test::data_path(kSamplePhoto + "_mask.png"));
  std::vector<Eigen::Array3f> source, target;
  std::vector<float> weights;
  const Eigen::Array3f gain(1.6f, 0.7f, 0.55f), offset(-0.1f, 0.05f, 0.2f);
  for (int y = 0; y < photo.height; ++y) {
    for (int x = 0; x < photo.width; ++x) {
      if (mask.at(x, y, 0) < 0.5f) continue;
      const Eigen::Array3f colour(photo.at(x, y, 0), photo.at(x, y, 1), photo.at(x, y, 2));
      source.push_back(colour);
      target.push_back(gain * colour + offset);
      weights.push_back(1.0f);
    }
  }
  REQUIRE(source.size() > 1000);
  const ColourTransfer transfer = match_colour_statistics(source, target, weights);
  CHECK((transfer.gain - gain).abs().maxCoeff() < 1e-4f);
  CHECK((transfer.offset - offset).abs().maxCoeff() < 1e-4f);
  // A flat source only moves to the target's mean; no weight at all is the identity.
  const std::vector<Eigen::Array3f> flat(source.size(), Eigen::Array3f(0.2f, 0.2f, 0.2f));
  const ColourTransfer moved = match_colour_statistics(flat, target, weights);
  Eigen::Array3f mean = Eigen::Array3f::Zero();
  for (const Eigen::Array3f& t : target) mean += t / float(target.size());
  CHECK((moved.apply(flat[0]) - mean).abs().maxCoeff() < 1e-4f);
  const ColourTransfer none =
      match_colour_statistics(source, target, std::vector<float>(source.size(), 0.0f));
  CHECK((none.gain == 1.0f).all());
  CHECK_THROWS_AS(match_colour_statistics(source, flat, {1.0f}), Error);
}

TEST_CASE("the photo texture renders a non-square real-textured photo back in its input view") {
  const Mesh mesh = car_shaped_template();
  const WeakPerspectiveCamera<float> photo_camera = three_quarter_camera();
  const WidePhoto w = wide_photo(mesh, photo_camera);
  const inversion::PreparedPhoto prepared = inversion::prepare_photo(w.photo, w.mask);
  const WeakPerspectiveCamera<float> crop_camera =
      inversion::camera_in_crop(photo_camera, prepared);
  // The generated texture: grey-blue, far from the photo's colours.
  const PlanarMap generated = constant_texture(64, {-0.2f, -0.1f, 0.3f});
  const PhotoTexture out =
      photo_texture(input_for(mesh, crop_camera, w, prepared, generated), kDefaultPhotoTextureSize);
  const TextureSummary& s = out.summary;
  MESSAGE("seen ", s.seen, ", mirrored ", s.mirrored, ", generated ", s.generated, " of ",
          s.covered_texels, " covered texels");
  CHECK(s.written == TextureSource::photo);
  CHECK_FALSE(s.warning);
  CHECK(s.seen + s.mirrored + s.generated == doctest::Approx(1.0));
  CHECK(s.seen > 0.3);
  CHECK(s.mirrored > 0.05);
  CHECK(s.generated > 0.02);
  REQUIRE(out.texture.width == kDefaultPhotoTextureSize);
  CHECK(out.texture.values.allFinite());
  CHECK(out.texture.values.cwiseAbs().maxCoeff() <= 1.0f);

  // The input view: rendered with the crop camera and the photo texture, against the crop photo,
  // inside both masks.
  const render::RenderResult r = render_view(mesh, crop_camera, out.texture, prepared.image.width);
  Image picture(r.image.width, r.image.height, 3), both(r.image.width, r.image.height, 1);
  for (size_t i = 0; i < r.hard_mask.pixels.size(); ++i) {
    both.pixels[i] = r.hard_mask.pixels[i] * prepared.mask.pixels[i];
    for (int c = 0; c < 3; ++c) picture.pixels[3 * i + c] = image_value(r.image.pixels[3 * i + c]);
  }
  const double psnr = metrics::masked_psnr(picture, prepared.image, both);
  MESSAGE("input-view PSNR inside both masks: ", psnr, " dB");
  CHECK(psnr > 30.0);

  // Texels that only their mirror's photo colour fills hold exactly that colour; generated-only
  // texels hold the generated colour moved to the photo's statistics (its mean: it is flat).
  const int n = out.texture.width;
  int mirrored_only = 0, generated_only = 0;
  for (int row = 0; row < n; ++row) {
    for (int col = 0; col < n; ++col) {
      const float red = out.sources.at(col, row, 0), green = out.sources.at(col, row, 1),
                  blue = out.sources.at(col, row, 2);
      if (blue == 1.0f && green == 0.0f) {
        ++mirrored_only;
        const int mirror = mirror_texel_column(col, n);
        CHECK((texel_of(out.texture, col, row) - texel_of(out.texture, mirror, row))
                  .abs()
                  .maxCoeff() < 1e-6f);
        CHECK(out.sources.at(mirror, row, 1) == 1.0f);
      } else if (red == 1.0f) {
        ++generated_only;
        const Eigen::Array3f expected =
            s.colour_match.apply(Eigen::Array3f(-0.2f, -0.1f, 0.3f)).min(1.0f).max(-1.0f);
        CHECK((texel_of(out.texture, col, row) - expected).abs().maxCoeff() < 1e-5f);
      }
    }
  }
  CHECK(mirrored_only > 1000);
  CHECK(generated_only > 100);
}

TEST_CASE("no texel seen: a warning and the generated texture, never an empty one") {
  const Mesh mesh = car_shaped_template();
  const WeakPerspectiveCamera<float> photo_camera = three_quarter_camera();
  const WidePhoto w = wide_photo(mesh, photo_camera);
  const inversion::PreparedPhoto prepared = inversion::prepare_photo(w.photo, w.mask);
  const PlanarMap generated =
      texture_from_image(read_image(test::data_path(kSamplePhoto + ".png")));
  const PlanarMap expected = resample_texture(generated, 64, 64);
  auto check_fallback = [&](const PhotoTexture& out, const std::string& reason) {
    REQUIRE(out.summary.warning);
    CHECK_MESSAGE(out.summary.warning->find(reason) != std::string::npos, *out.summary.warning);
    CHECK(out.summary.written == TextureSource::generated);
    CHECK(out.summary.generated == 1.0);
    CHECK(out.texture.values == expected.values);
  };
  SUBCASE("a camera that sees nothing of the mesh") {
    WeakPerspectiveCamera<float> away = inversion::camera_in_crop(photo_camera, prepared);
    away.tx += 40.0f;  // the mesh lands far right of the photo
    check_fallback(photo_texture(input_for(mesh, away, w, prepared, generated), 64),
                   "falls inside the photo's mask");
    away.scale = 0.0f;  // every face collapses to a point: no surface faces the camera
    check_fallback(photo_texture(input_for(mesh, away, w, prepared, generated), 64),
                   "sees none of the mesh");
  }
  SUBCASE("a mask that leaves no texel visible") {
    WidePhoto corner = w;
    for (float& m : corner.mask.pixels) m = 0.0f;
    for (int y = 0; y < 10; ++y) {
      for (int x = 0; x < 10; ++x) corner.mask.at(x, y, 0) = 1.0f;  // the photo's top-left corner
    }
    check_fallback(photo_texture(input_for(mesh, inversion::camera_in_crop(photo_camera, prepared),
                                           corner, prepared, generated),
                                 64),
                   "falls inside the photo's mask");
  }
}

TEST_CASE("the photo texture refuses an odd size, in the options and in the builder") {
  ReconstructionOutputOptions options;
  options.texture_size = 511;
  CHECK_THROWS_WITH_AS(validate(options), doctest::Contains("even texture size"), Error);
  options.texture = TextureSource::generated;
  CHECK_NOTHROW(validate(options));
  CHECK(parse_texture_source("generated") == TextureSource::generated);
  CHECK_THROWS_WITH_AS(parse_texture_source("both"), doctest::Contains("photo or generated"),
                       Error);
  const Mesh mesh = car_shaped_template();
  const WidePhoto w = wide_photo(mesh, three_quarter_camera());
  const inversion::PreparedPhoto prepared = inversion::prepare_photo(w.photo, w.mask);
  const PlanarMap generated = constant_texture(8, {0, 0, 0});
  CHECK_THROWS_WITH_AS(
      photo_texture(input_for(mesh, three_quarter_camera(), w, prepared, generated), 63),
      doctest::Contains("even texture size"), Error);
}

TEST_CASE("texel distances wrap around in u, and dilation fills every unknown texel") {
  constexpr int kWidth = 16, kHeight = 4;
  std::vector<unsigned char> inside(kWidth * kHeight, 1);
  for (int row = 0; row < kHeight; ++row) inside[size_t(row * kWidth + 2)] = 0;  // column 2 out
  const std::vector<float> d = distance_to_outside(inside, kWidth, kHeight, 100.0f);
  CHECK(d[2] == 0.0f);
  CHECK(d[3] == doctest::Approx(1.0));
  CHECK(d[1] == doctest::Approx(1.0));
  CHECK(d[15] == doctest::Approx(3.0));  // across the wrap: 15 → 0 → 1 → 2
  CHECK(d[10] == doctest::Approx(8.0));  // the farthest column, either way round
  PlanarMap texture(3, kHeight, kWidth);
  std::vector<unsigned char> known(kWidth * kHeight, 0);
  for (int c = 0; c < 3; ++c) texture.at(c, 1, 15) = 0.5f;
  known[size_t(1 * kWidth + 15)] = 1;
  dilate_into_unknown(texture, known);
  CHECK((texture.values.array() == 0.5f).all());
}
