// meshinv render: a textured mesh through the DIB-R-style renderer, from one camera or as the
// evaluation turntable.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "core/render/renderer.h"
#include "core/render/turntable.h"
#include "geometry/atomic_output.h"
#include "geometry/camera_json.h"
#include "geometry/contact_sheet.h"
#include "geometry/error.h"
#include "geometry/mesh_io.h"
#include "geometry/texture_image.h"
#include "tools/arguments.h"
#include "tools/commands.h"

namespace meshinv::cli {
namespace {

namespace fs = std::filesystem;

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

PlanarMap load_texture(const Arguments& args, const MeshFile& mesh, const std::string& mesh_path) {
  std::string path;
  if (args.has("texture")) {
    path = *args.get("texture");
  } else if (!mesh.texture_file.empty()) {
    path = (fs::path(mesh_path).parent_path() / mesh.texture_file).string();
  } else {
    throw file_error(mesh_path, "names no texture; give one with --texture");
  }
  return texture_from_image(read_image(path));
}

// RGBA picture of a render: colour x/2 + 1/2, alpha = hard mask.
Image rgba_picture(const render::RenderResult& r) {
  Image picture(r.image.width, r.image.height, 4);
  for (size_t p = 0; p < r.hard_mask.pixels.size(); ++p) {
    for (int c = 0; c < 3; ++c) {
      picture.pixels[p * 4 + size_t(c)] = image_value(r.image.pixels[p * 3 + size_t(c)]);
    }
    picture.pixels[p * 4 + 3] = r.hard_mask.pixels[p];
  }
  return picture;
}

void fit_into_unit_ball(MatrixX3fR& vertices) {
  const Eigen::RowVector3f centre =
      0.5f * (vertices.colwise().minCoeff() + vertices.colwise().maxCoeff());
  vertices.rowwise() -= centre;
  const float radius = vertices.rowwise().norm().maxCoeff();
  if (radius > 0) vertices /= radius;
}

void warn_degenerate(int count) {
  if (count > 0) {
    std::cerr << "meshinv render: warning: skipped " << count << " degenerate faces\n";
  }
}

}  // namespace

int run_render_command(int argc, char** argv) {
  const Arguments args(argc, argv, 2, kOptions);
  if (args.has("help")) {
    std::cout << kUsage << usage_lines(kOptions);
    return 0;
  }
  if (args.positionals().size() != 1) throw Error(std::string("expected one MESH\n") + kUsage);
  const std::string mesh_path = args.positionals()[0];
  const std::string output = args.require("output");
  if (args.has("camera") == args.has("views")) {
    throw Error(std::string("give exactly one of --camera and --views\n") + kUsage);
  }
  const int size = args.get_int("size", 256);
  if (size < 8 || size > 8192)
    throw Error("option --size must be in [8, 8192], got " + std::to_string(size));

  const MeshFile mesh_file = read_mesh(mesh_path);
  const std::string dropped = dropped_faces_warning(mesh_file, mesh_path);
  if (!dropped.empty()) std::cerr << "meshinv render: warning: " << dropped << "\n";
  if (!mesh_file.has_wedge_uvs)
    throw file_error(mesh_path, "has no texture coordinates to render with");
  MeshArrays mesh = extract_mesh_arrays(mesh_file.mesh);
  if (args.has("fit")) fit_into_unit_ball(mesh.vertices);
  const PlanarMap texture = load_texture(args, mesh_file, mesh_path);
  render::RenderSettings settings;
  settings.width = settings.height = size;
  settings.shading = args.has("shading");

  // Every output file is staged and they appear together, or none does.
  StagedOutput staged;
  if (args.has("views")) {
    if (args.has("mask-out") || args.has("soft-mask-out")) {
      throw Error("--mask-out and --soft-mask-out go with --camera, not with --views");
    }
    const int views = args.get_int("views", render::kTurntableViews);
    if (views < 1 || views > 360) throw Error("option --views must be in [1, 360]");
    const std::vector<Image> pictures = render::render_turntable(mesh, texture, settings, views);
    const std::vector<render::TurntableView> cameras = render::turntable_views(views);
    const fs::path out(output);
    for (size_t k = 0; k < pictures.size(); ++k) {
      char suffix[16];
      std::snprintf(suffix, sizeof suffix, "_%03d", cameras[k].azimuth_degrees);
      write_image(staged, (out.parent_path() / (out.stem().string() + suffix + ".png")).string(),
                  pictures[k]);
    }
    const int columns = views >= 12 ? 4 : std::max(1, views);
    write_image(staged, output, contact_sheet(pictures, columns));
    staged.commit();
    std::cout << "wrote " << views << " views and the contact sheet " << output << "\n";
    return 0;
  }

  settings.soft_silhouette = args.has("soft-mask-out");
  render::Renderer renderer(settings);
  const MatrixX3fR ndc = project(read_camera_json(*args.get("camera")), mesh.vertices);
  const render::RenderResult& result = renderer.render(ndc, mesh, texture);
  warn_degenerate(result.degenerate_faces);
  write_image(staged, output, rgba_picture(result));
  if (args.has("mask-out")) write_image(staged, *args.get("mask-out"), result.hard_mask);
  if (args.has("soft-mask-out")) write_image(staged, *args.get("soft-mask-out"), result.soft_mask);
  staged.commit();
  float covered = 0;
  for (const float m : result.hard_mask.pixels) covered += m;
  std::cout << "wrote " << output << ": " << size << "x" << size << ", " << covered
            << " pixels covered\n";
  return 0;
}

}  // namespace meshinv::cli
