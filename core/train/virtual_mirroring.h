#pragma once
// ConvMesh's "virtual mirroring" of pseudo-GT samples (method-reference §7): with probability
// 1/2 a sample's UV maps are reflected in x, `mirror_tex` = flip in u then roll by W/2 (a row
// 0..7 becomes 3,2,1,0,7,6,5,4). For the image-space PatchGAN the photo is flipped horizontally
// and the camera reflected to match; MeshInversion instead applied mirror_tex to the photo
// itself (its quirk, §7), which produces an image no camera sees.
#include "geometry/camera.h"
#include "geometry/planar_map.h"

namespace meshinv::train {

// mirror_tex of a full UV map (any channel count; even width).
PlanarMap mirror_uv_map(const PlanarMap& map);
// The image reflected left–right.
PlanarMap flip_image_horizontally(const PlanarMap& image);
// The camera that sees the x-reflected object as the reflected photo: R' = S·R·S with
// S = diag(−1, 1, 1), i.e. q = (w, x, y, z) → (w, x, −y, −z), and tx' = −tx (pixel centres
// reflect exactly in NDC).
WeakPerspectiveCamera<float> mirror_camera(const WeakPerspectiveCamera<float>& camera);

}  // namespace meshinv::train
