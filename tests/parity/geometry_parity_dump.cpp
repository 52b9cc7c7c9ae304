// Writes the inputs and our outputs of the geometry conventions to .npy files, for
// geometry_parity.py to recompute with PyTorch the way the reference code does.
// Usage: geometry_parity_dump OUTPUT_FOLDER
#include <iostream>
#include <random>

#include "geometry/camera.h"
#include "geometry/half_map.h"
#include "geometry/map_sampling.h"
#include "geometry/mesh_map_decoder.h"
#include "geometry/npy.h"
#include "geometry/template_sphere.h"

using namespace meshinv;

namespace {

std::string output_folder;

void dump(const std::string& name, std::vector<size_t> shape, const float* data) {
  size_t count = 1;
  for (const size_t d : shape) count *= d;
  write_npy(output_folder + "/" + name + ".npy",
            {std::move(shape), std::vector<float>(data, data + count)});
}

void dump_map(const std::string& name, const PlanarMap& map) {
  dump(name, {size_t(map.channels), size_t(map.height), size_t(map.width)}, map.values.data());
}

PlanarMap random_map(int c, int h, int w, std::mt19937& rng) {
  std::normal_distribution<float> normal;
  PlanarMap map(c, h, w);
  for (Eigen::Index i = 0; i < map.values.size(); ++i) map.values[i] = normal(rng);
  return map;
}

void dump_template(int rings) {
  const std::string prefix = "template" + std::to_string(rings) + "_";
  const Mesh mesh = make_template_sphere(rings);
  const MeshArrays arrays = extract_mesh_arrays(mesh);
  const size_t nv = size_t(arrays.vertices.rows()), nf = size_t(arrays.faces.rows());
  dump(prefix + "vertices", {nv, 3}, arrays.vertices.data());
  const Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor> faces = arrays.faces.cast<float>();
  const Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor> face_uvs =
      arrays.face_uvs.cast<float>();
  dump(prefix + "faces", {nf, 3}, faces.data());
  dump(prefix + "face_uvs", {nf, 3}, face_uvs.data());
  dump(prefix + "uvs", {size_t(arrays.uvs.rows()), 2}, arrays.uvs.data());

  std::mt19937 rng(100 + unsigned(rings));
  const PlanarMap mesh_map = random_map(3, 32, 32, rng);
  const MeshMapDecoder decoder(mesh, 32, 32);
  const MatrixX3fR deformed = decoder.vertices(mesh_map);
  dump_map(prefix + "mesh_map", mesh_map);
  dump(prefix + "deformed", {nv, 3}, deformed.data());

  // Projection of the deformed mesh with a non-unit quaternion, and its vector–Jacobian product.
  WeakPerspectiveCamera<float> camera;
  camera.scale = 0.8f;
  camera.tx = 0.05f;
  camera.ty = -0.12f;
  camera.quaternion = Eigen::Vector4f(0.9f, 0.2f, -0.35f, 0.1f);
  const Eigen::Matrix<float, 7, 1> camera_vector = camera.to_vector();
  MatrixX3fR upstream(Eigen::Index(nv), 3);
  std::normal_distribution<float> normal;
  for (float& x : upstream.reshaped()) x = normal(rng);
  dump(prefix + "camera", {7}, camera_vector.data());
  dump(prefix + "ndc_upstream", {nv, 3}, upstream.data());
  for (const QuaternionMode mode : {QuaternionMode::raw, QuaternionMode::normalized}) {
    const std::string tag = mode == QuaternionMode::raw ? "raw" : "normalized";
    const MatrixX3fR ndc = project(camera, deformed, mode);
    const ProjectionGradient<float> grad = project_backward(camera, deformed, upstream, mode);
    dump(prefix + "ndc_" + tag, {nv, 3}, ndc.data());
    dump(prefix + "ndc_grad_vertices_" + tag, {nv, 3}, grad.vertices.data());
    dump(prefix + "ndc_grad_camera_" + tag, {7}, grad.camera.data());
  }
  // Mesh-map gradient of ⟨vertices(map), upstream⟩.
  const PlanarMap map_gradient = decoder.vertices_adjoint(upstream);
  dump_map(prefix + "mesh_map_grad", map_gradient);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: geometry_parity_dump OUTPUT_FOLDER\n";
    return 2;
  }
  output_folder = argv[1];
  dump_template(16);
  dump_template(31);

  std::mt19937 rng(7);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  // Texture sampling at random UVs (u anywhere, v anywhere in [0, 1]) and its map adjoint.
  const PlanarMap texture = random_map(3, 64, 96, rng);
  const int n = 2000;
  MatrixX2fR uvs(n, 2);
  for (float& x : uvs.reshaped()) x = uniform(rng);
  const PointSampler sampler(uvs, texture.width, texture.height);
  const Eigen::MatrixXf samples = sampler.sample(texture);
  const Eigen::MatrixXf upstream = Eigen::MatrixXf::Random(n, 3);
  const Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor> samples_rm = samples;
  const Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor> upstream_rm = upstream;
  dump_map("texture", texture);
  dump("texture_uvs", {size_t(n), 2}, uvs.data());
  dump("texture_samples", {size_t(n), 3}, samples_rm.data());
  dump("texture_upstream", {size_t(n), 3}, upstream_rm.data());
  dump_map("texture_grad", sampler.sample_adjoint(upstream));

  // Half map → full map, and pole adjustment.
  const PlanarMap half = random_map(3, 32, 16, rng);
  PlanarMap adjusted = half;
  adjust_poles(adjusted);
  dump_map("half_map", half);
  dump_map("half_map_symmetrized", symmetrize_half_map(half));
  dump_map("half_map_pole_adjusted", adjusted);
  return 0;
}
