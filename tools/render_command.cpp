// meshinv render: a textured mesh through the DIB-R-style renderer, from one camera or as the
// evaluation turntable.
#include <iostream>

#include "core/render/render_files.h"
#include "core/render/render_input.h"
#include "core/render/renderer.h"
#include "core/render/turntable.h"
#include "core/render/turntable_files.h"
#include "geometry/camera_json.h"
#include "geometry/error.h"
#include "tools/arguments.h"
#include "tools/commands.h"

namespace meshinv::cli {
namespace {

const std::vector<OptionSpec> kOptions = {
    {"texture", true, "texture image (default: the one the mesh file names)"},
    {"camera", true, "camera JSON: {scale, translation [tx, ty], rotation [qw, qx, qy, qz]}"},
    {"size", true, "image side in pixels (default 256, the inversion size)"},
    {"output", true, "output PNG (RGBA; with --views: the contact sheet)"},
    {"mask-out", true, "also write the hard mask to this PNG"},
    {"soft-mask-out", true, "also write the soft silhouette to this PNG"},
    {"views", true, "turntable of N views (12: the evaluation protocol, every 30 degrees)"},
    {"shading", false, "Lambert shading with one light (for datasets; not the inversion look)"},
    {"fit", false, "centre the mesh and scale it into the unit ball first (for arbitrary meshes)"},
    {"help", false, "show this help"},
};

constexpr char kUsage[] =
    "usage: meshinv render MESH (--camera CAM.json | --views 12) [--texture T] [--size 256] -o "
    "out.png\n";

}  // namespace

int run_render_command(int argc, char** argv) {
  const Arguments args(argc, argv, 2, kOptions);
  if (printed_help(args, kUsage, kOptions)) return 0;
  if (args.positionals().size() != 1) throw Error(std::string("expected one MESH\n") + kUsage);
  const std::string mesh_path = args.positionals()[0];
  const std::string output = args.require("output");
  if (args.has("camera") == args.has("views")) {
    throw Error(std::string("give exactly one of --camera and --views\n") + kUsage);
  }
  const int size = args.get_int("size", 256, 8, 8192);

  const render::RenderInput input = render::read_render_input(
      mesh_path, args.get("texture"), args.has("fit"), [](const std::string& warning) {
        std::cerr << "meshinv render: warning: " << warning << "\n";
      });
  render::RenderSettings settings;
  settings.width = settings.height = size;
  settings.shading = args.has("shading");

  if (args.has("views")) {
    if (args.has("mask-out") || args.has("soft-mask-out")) {
      throw Error("--mask-out and --soft-mask-out go with --camera, not with --views");
    }
    const int views = args.get_int("views", render::kTurntableViews, 1, 360);
    render::write_turntable_files(input.mesh, input.texture, settings, views, output);
    std::cout << "wrote " << views << " views and the contact sheet " << output << "\n";
    return 0;
  }

  settings.soft_silhouette = args.has("soft-mask-out");
  render::Renderer renderer(settings);
  const MatrixX3fR ndc = project(read_camera_json(*args.get("camera")), input.mesh.vertices);
  const render::RenderResult& result = renderer.render(ndc, input.mesh, input.texture);
  if (result.degenerate_faces > 0) {
    std::cerr << "meshinv render: warning: skipped " << result.degenerate_faces
              << " degenerate faces\n";
  }
  render::write_render_files(result, {output, args.get("mask-out"), args.get("soft-mask-out")});
  float covered = 0;
  for (const float m : result.hard_mask.pixels) covered += m;
  std::cout << "wrote " << output << ": " << size << "x" << size << ", " << covered
            << " pixels covered\n";
  return 0;
}

}  // namespace meshinv::cli
