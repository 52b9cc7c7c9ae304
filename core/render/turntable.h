#pragma once
// The evaluation turntable of MeshInversion (method-reference §8): the canonical rotation
// R0 = Rz(60°)·Ry(−90°), then azimuths 0, 30, …, 330° about y (q = q_az ⊗ q0), vertices centred
// at their mean and scaled by 0.7, no translation; renders composited on white.
#include <vector>

#include "core/render/renderer.h"
#include "geometry/camera.h"

namespace meshinv::render {

inline constexpr float kTurntableScale = 0.7f;  // method-reference §8 ("novel_view")
inline constexpr int kTurntableViews = 12;

struct TurntableView {
  int azimuth_degrees;
  WeakPerspectiveCamera<float> camera;  // applies to the mean-centred vertices
};

// The canonical quaternion q0 = (0.6124, 0.3536, −0.6124, 0.3536) (w, x, y, z).
Eigen::Vector4f turntable_canonical_quaternion();

// `views` views at azimuths 360°·k/views (12 → every 30°, the reference's protocol).
std::vector<TurntableView> turntable_views(int views = kTurntableViews);

// `views` cameras that spin the object about the picture's vertical axis starting from `photo`'s
// rotation (view 0 sees it as the photo does): q_k = Ry(360°·k/views) ⊗ q_photo, at the
// turntable's scale, no translation. Unlike turntable_views(), whose R0 suits CUB's canonical
// birds, this shows any object upright when its photo does (reconstruct's turntable.png).
std::vector<WeakPerspectiveCamera<float>> photo_turntable_cameras(
    const WeakPerspectiveCamera<float>& photo, int views = kTurntableViews);

// Vertices minus their mean, as the reference centres them for novel views.
MatrixX3fR centred_vertices(const MatrixX3fR& vertices);

// The reference's white-background picture of a render: image/2 + 0.5 + (1 − mask), clamped to
// [0, 1], for textures in [−1, 1].
Image white_background_picture(const RenderResult& render);

// Renders `mesh` (object-space vertices, centred at their mean first) with `texture` from each
// camera, hard silhouette only, and returns the white-background pictures.
std::vector<Image> render_centred_views(const MeshArrays& mesh, const PlanarMap& texture,
                                        const RenderSettings& settings,
                                        const std::vector<WeakPerspectiveCamera<float>>& cameras);

// Renders all views of `mesh` (object-space vertices) with `texture` and returns their pictures.
std::vector<Image> render_turntable(const MeshArrays& mesh, const PlanarMap& texture,
                                    const RenderSettings& settings, int views = kTurntableViews);

}  // namespace meshinv::render
