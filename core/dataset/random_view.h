#pragma once
// Random weak-perspective cameras for rendering a dataset of canonical assets (docs/datasets.md):
// azimuth all round the up axis, elevation in a range, scale and translation jittered while the
// whole object stays inside the picture.
#include <Eigen/Core>
#include <random>

#include "geometry/camera.h"
#include "geometry/mesh_arrays.h"

namespace meshinv::dataset {

struct ViewSampling {
  float elevation_min_degrees = -10, elevation_max_degrees = 40;
  // The object's projected bounding box takes this fraction of the picture (its larger side).
  float fill_min = 0.55f, fill_max = 0.9f;
  float margin = 0.03f;  // NDC kept free at the border after the translation jitter
};

struct View {
  float azimuth_degrees = 0, elevation_degrees = 0;
  WeakPerspectiveCamera<float> camera;
};

// Rotation of azimuth 0, elevation 0: the turntable's canonical pose R0 = Rz(60°)·Ry(−90°)
// (method-reference §8) without its 30° roll, Rz(90°)·Ry(−90°): canonical +z (up) to the top of
// the picture, +y (front) to its left, the −x side towards the camera.
Eigen::Vector4f upright_side_quaternion();

// q = Rx(elevation) ⊗ Ry(azimuth) ⊗ upright: azimuth spins about the picture's vertical (the
// object's up), positive elevation looks down on the object.
Eigen::Vector4f view_quaternion(float azimuth_degrees, float elevation_degrees);

// A random view of `vertices` (#V by 3, canonical frame): azimuth uniform in [0, 360),
// elevation uniform in the range, scale such that the projected box fills a uniform fraction of
// the picture, translation uniform among those that keep the box `margin` inside the border.
View sample_view(const MatrixX3fR& vertices, const ViewSampling& sampling, std::mt19937& rng);

}  // namespace meshinv::dataset
