#include "geometry/texture_projection.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <string>

#include "geometry/bilinear.h"
#include "geometry/error.h"
#include "geometry/image_io.h"
#include "geometry/planar_map.h"

namespace meshinv {
namespace {

// A bilinear mask value at or above this lets a texel take the photo's colour: the projected
// point lies on the object's side of the silhouette.
constexpr float kFilledMaskLevel = 0.5f;

// Photo colour premultiplied by the binary mask, and the mask, as 4 planes: one bilinear lookup
// then gives the mask-weighted colour (Σ w·m·c / Σ w·m) and the mask level.
PlanarMap masked_photo_planes(const Image& photo, const Image& mask) {
  PlanarMap planes(4, photo.height, photo.width);
  for (int y = 0; y < photo.height; ++y) {
    for (int x = 0; x < photo.width; ++x) {
      const float m = mask.at(x, y, 0) > kMaskThreshold ? 1.0f : 0.0f;
      for (int c = 0; c < 3; ++c) {
        planes.at(c, y, x) = m * photo.at(x, y, photo.channels >= 3 ? c : 0);
      }
      planes.at(3, y, x) = m;
    }
  }
  return planes;
}

// Per face: whether it faces the camera in NDC (normal z > 0; the renderer culls the others).
std::vector<unsigned char> front_facing(const MatrixX3fR& ndc, const MatrixX3iR& faces) {
  std::vector<unsigned char> front(size_t(faces.rows()));
  for (Eigen::Index f = 0; f < faces.rows(); ++f) {
    const Eigen::Vector3f a = ndc.row(faces(f, 0)), b = ndc.row(faces(f, 1)),
                          c = ndc.row(faces(f, 2));
    front[size_t(f)] = (b - a).cross(c - a).z() > 0.0f ? 1 : 0;
  }
  return front;
}

// #V by 3 area-weighted vertex normals in NDC (not normalised): interpolated over a face, they
// give a viewing angle that varies smoothly across faces, unlike the faces' own normals.
MatrixX3fR vertex_normals(const MatrixX3fR& ndc, const MatrixX3iR& faces) {
  MatrixX3fR normals = MatrixX3fR::Zero(ndc.rows(), 3);
  for (Eigen::Index f = 0; f < faces.rows(); ++f) {
    const Eigen::Vector3f a = ndc.row(faces(f, 0)), b = ndc.row(faces(f, 1)),
                          c = ndc.row(faces(f, 2));
    const Eigen::RowVector3f normal = (b - a).cross(c - a).transpose();
    for (int k = 0; k < 3; ++k) normals.row(faces(f, k)) += normal;
  }
  return normals;
}

// The cosine of the viewing angle (the view ray is −z) of the interpolated vertex normal of
// atlas sample `i`, clamped to [0, 1].
float sample_facing(const UvAtlasSamples& atlas, size_t i, const MatrixX3iR& faces,
                    const MatrixX3fR& normals) {
  Eigen::Vector3f normal = Eigen::Vector3f::Zero();
  for (int k = 0; k < 3; ++k) {
    normal += atlas.barycentrics[i][k] * normals.row(faces(atlas.face[i], k)).transpose();
  }
  const float length = normal.norm();
  return length > 0.0f ? std::clamp(normal.z() / length, 0.0f, 1.0f) : 0.0f;
}

}  // namespace

TextureProjector::TextureProjector(const Mesh& mesh_with_wedge_uvs,
                                   const TextureProjectionOptions& options)
    : options_(options),
      mesh_(extract_mesh_arrays(mesh_with_wedge_uvs)),
      atlas_(rasterize_uv_atlas(mesh_, options.width, options.height, options.rows)) {}

ProjectedTexture TextureProjector::project(const MatrixX3fR& vertices,
                                           const WeakPerspectiveCamera<float>& camera,
                                           const Image& photo, const Image& mask) {
  return project(vertices, camera, photo, mask, whole_photo_window(photo.width, photo.height));
}

ProjectedTexture TextureProjector::project(const MatrixX3fR& vertices,
                                           const WeakPerspectiveCamera<float>& camera,
                                           const Image& photo, const Image& mask,
                                           const NdcWindow& window) {
  if (!(window.width > 0 && window.height > 0)) {
    throw Error("texture projection: the photo window has no area");
  }
  if (vertices.rows() != mesh_.vertices.rows()) {
    throw Error("texture projection: " + std::to_string(vertices.rows()) +
                " vertex positions for a mesh of " + std::to_string(mesh_.vertices.rows()));
  }
  if (photo.width != mask.width || photo.height != mask.height) {
    throw Error("texture projection: the photo is " + std::to_string(photo.width) + "×" +
                std::to_string(photo.height) + " but the mask " + std::to_string(mask.width) + "×" +
                std::to_string(mask.height));
  }
  if (photo.width < 2 || photo.height < 2 || photo.channels < 1 || mask.channels < 1) {
    throw Error("texture projection: the photo is smaller than 2×2 or has no channel");
  }
  const MatrixX3fR ndc = meshinv::project(camera, vertices, options_.quaternion_mode);
  if (!ndc.allFinite()) throw Error("texture projection: a projected vertex is not finite");
  if (scene_) {
    scene_->set_vertices(ndc);
  } else {
    scene_ = std::make_unique<EmbreeScene>(ndc, mesh_.faces);
  }

  const MatrixX3fR points = sample_points(atlas_, mesh_.faces, ndc);
  const std::vector<unsigned char> unoccluded = unoccluded_in_ndc(
      *scene_, points, visibility_tolerance(*scene_, options_.relative_tolerance));
  const std::vector<unsigned char> front = front_facing(ndc, mesh_.faces);
  const MatrixX3fR normals = vertex_normals(ndc, mesh_.faces);

  const PlanarMap planes = masked_photo_planes(photo, mask);
  ProjectedTexture result;
  result.texture = Image(options_.width, options_.height, 4);
  result.visible.assign(size_t(options_.width) * options_.height, 0);
  result.facing.assign(result.visible.size(), 0.0f);
  result.covered_texels = atlas_.covered_texels;
  const float W = float(photo.width), H = float(photo.height);
  for (size_t i = 0; i < atlas_.texel.size(); ++i) {
    const int texel = atlas_.texel[i];
    const int col = texel % options_.width, row = texel / options_.width;
    if (result.texture.at(col, row, 3) > 0.0f) continue;  // an earlier sample filled it
    if (!front[size_t(atlas_.face[i])] || !unoccluded[i]) continue;
    result.visible[size_t(texel)] = 1;
    result.facing[size_t(texel)] =
        std::max(result.facing[size_t(texel)], sample_facing(atlas_, i, mesh_.faces, normals));
    // NDC → pixel coordinates with pixel centres at integers (NdcWindow's convention).
    const float px =
        float(window.x0 + 0.5 * (points(Eigen::Index(i), 0) + 1.0) * window.width - 0.5);
    const float py =
        float(window.y0 + 0.5 * (1.0 - points(Eigen::Index(i), 1)) * window.height - 0.5);
    if (!(px >= -0.5f && px <= W - 0.5f && py >= -0.5f && py <= H - 0.5f)) continue;
    // bilinear_tap's UV conventions: column u·W − 0.5, row (1 − v)(H − 1); clamping to the
    // outer pixel centres keeps its u-wrap out of play.
    const float cx = std::min(std::max(px, 0.0f), W - 1.0f);
    const float cy = std::min(std::max(py, 0.0f), H - 1.0f);
    const BilinearTap tap =
        bilinear_tap((cx + 0.5f) / W, 1.0f - cy / (H - 1.0f), photo.width, photo.height);
    float sample[4];
    sample_bilinear(planes, tap, sample);
    if (sample[3] < kFilledMaskLevel) continue;
    for (int c = 0; c < 3; ++c) result.texture.at(col, row, c) = sample[c] / sample[3];
    result.texture.at(col, row, 3) = 1.0f;
    ++result.filled_texels;
  }
  for (unsigned char v : result.visible) result.visible_texels += v;
  return result;
}

ProjectedTexture project_photo_to_texture(const Mesh& mesh_with_wedge_uvs,
                                          const WeakPerspectiveCamera<float>& camera,
                                          const Image& photo, const Image& mask,
                                          const TextureProjectionOptions& options) {
  TextureProjector projector(mesh_with_wedge_uvs, options);
  return projector.project(projector.mesh().vertices, camera, photo, mask);
}

}  // namespace meshinv
