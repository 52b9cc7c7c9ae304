// meshinv template: write the ConvMesh template sphere with a UV checker texture.
#include <iostream>

#include "geometry/error.h"
#include "geometry/mesh_io.h"
#include "geometry/template_sphere.h"
#include "geometry/uv_checker.h"
#include "tools/arguments.h"
#include "tools/commands.h"

namespace meshinv::cli {
namespace {

const std::vector<OptionSpec> kOptions = {
    {"rings", true, "latitude bands: 16 (CUB template, default) or 31 (cars)"},
    {"segments", true, "longitude segments (default 32, as every ConvMesh template)"},
    {"texture-size", true, "checker texture side in pixels (default 512)"},
    {"output", true, "output mesh: sphere.obj (+ .mtl + .png) or sphere.ply (+ .png)"},
    {"help", false, "show this help"},
};

}  // namespace

int run_template_command(int argc, char** argv) {
  const Arguments args(argc, argv, 2, kOptions);
  if (printed_help(args, "usage: meshinv template [--rings N] -o sphere.obj\n", kOptions)) return 0;
  const int rings = args.get_int("rings", 16);
  const int segments = args.get_int("segments", kTemplateSegments);
  const int texture_size = args.get_int("texture-size", 512, 16, 8192);
  const std::string output = args.require("output");
  const Mesh sphere = make_template_sphere(rings, segments);
  write_textured_mesh(output, sphere, make_uv_checker(texture_size));
  std::cout << "wrote " << output << ": template sphere with " << rings << " rings, "
            << sphere.n_vertices() << " vertices, " << sphere.n_faces() << " faces\n";
  return 0;
}

}  // namespace meshinv::cli
