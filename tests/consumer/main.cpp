// Builds the CUB template, decodes a flat mesh map and renders it through the installed meshinv.
#include <meshinv/core/render/renderer.h>
#include <meshinv/geometry/camera.h>
#include <meshinv/geometry/mesh_map_decoder.h>
#include <meshinv/geometry/template_sphere.h>

#include <iostream>

int main() {
  const meshinv::Mesh sphere = meshinv::make_template_sphere(16);
  const meshinv::MeshMapDecoder decoder(sphere, 32, 32);
  const meshinv::MatrixX3fR vertices = decoder.vertices(meshinv::PlanarMap(3, 32, 32));
  meshinv::WeakPerspectiveCamera<float> camera;
  camera.scale = 0.5f;
  const meshinv::MeshArrays mesh = meshinv::extract_mesh_arrays(sphere);
  const meshinv::PlanarMap texture(3, 8, 8);
  meshinv::render::Renderer renderer;
  const auto& image = renderer.render(meshinv::project(camera, vertices), mesh, texture);
  float covered = 0;
  for (const float m : image.hard_mask.pixels) covered += m;
  std::cout << sphere.n_vertices() << " vertices, " << sphere.n_faces() << " faces, "
            << decoder.symmetry().independent().size() << " independent, max |v| "
            << vertices.rowwise().norm().maxCoeff() << ", covered " << (covered > 12000) << "\n";
  return 0;
}
