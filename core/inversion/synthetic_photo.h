#pragma once
// A "photo" of a known generator sample, for evaluating the inversion where the answer is known:
// the sample rendered by the inversion's renderer from a given camera, on white, and its
// silhouette.
#include <cstdint>
#include <vector>

#include "core/prior/generator.h"
#include "geometry/camera.h"
#include "geometry/image_io.h"
#include "geometry/mesh_arrays.h"
#include "geometry/planar_map.h"

namespace meshinv::inversion {

struct SyntheticPhoto {
  Image photo;          // size × size × 3 in [0, 1], white background
  Image mask;           // size × size × 1 hard mask
  MatrixX3fR vertices;  // #V by 3 true vertex positions (16-ring template), object space
  PlanarMap texture;
};

// Throws meshinv::Error when the camera leaves nothing in view.
SyntheticPhoto render_generator_sample(prior::Generator& generator, const nn::Tensor& z,
                                       const std::vector<std::int64_t>& classes,
                                       const WeakPerspectiveCamera<float>& camera, int size);

}  // namespace meshinv::inversion
