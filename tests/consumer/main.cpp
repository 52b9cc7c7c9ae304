// Builds the CUB template and decodes a flat mesh map through the installed meshinv headers.
#include <meshinv/geometry/mesh_map_decoder.h>
#include <meshinv/geometry/template_sphere.h>

#include <iostream>

int main() {
  const meshinv::Mesh sphere = meshinv::make_template_sphere(16);
  const meshinv::MeshMapDecoder decoder(sphere, 32, 32);
  const meshinv::MatrixX3fR vertices = decoder.vertices(meshinv::PlanarMap(3, 32, 32));
  std::cout << sphere.n_vertices() << " vertices, " << sphere.n_faces() << " faces, "
            << decoder.symmetry().independent().size() << " independent, max |v| "
            << vertices.rowwise().norm().maxCoeff() << "\n";
  return 0;
}
