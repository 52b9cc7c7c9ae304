#include "core/reconstruction/reconstruction_files.h"

#include <fstream>
#include <vector>

#include "core/plot/loss_curves_svg.h"
#include "core/reconstruction/resize_image.h"
#include "core/render/turntable.h"
#include "geometry/camera_json.h"
#include "geometry/contact_sheet.h"
#include "geometry/error.h"
#include "geometry/mesh_arrays.h"
#include "geometry/mesh_io.h"
#include "geometry/npy.h"
#include "geometry/texture_image.h"

namespace meshinv::reconstruction {
namespace {

constexpr int kTurntableColumns = 4;

// The render (colours x/2 + 1/2) over the pre-processed photo where the mesh covers it.
Image overlay_picture(const inversion::InversionResult& r) {
  constexpr float kRenderOpacity = 0.7f;
  Image picture = r.input.image;
  for (int y = 0; y < picture.height; ++y) {
    for (int x = 0; x < picture.width; ++x) {
      const float a = kRenderOpacity * r.rendered_mask.at(x, y, 0);
      for (int c = 0; c < 3; ++c) {
        picture.at(x, y, c) =
            (1 - a) * picture.at(x, y, c) + a * image_value(r.rendered_image.at(x, y, c));
      }
    }
  }
  return picture;
}

}  // namespace

FolderContents reconstruction_folder_contents() {
  return {{"mesh.obj", "mesh.mtl", "mesh.png", "mesh.ply", "turntable.png", "overlay.png",
           "camera.json", "z.npy", "loss.svg", "report.json"},
          "report.json"};
}

void validate(const ReconstructionOutputOptions& options) {
  if (options.texture_size < 0 || options.texture_size > kMaxTextureSize) {
    throw Error("texture size must be in [0, " + std::to_string(kMaxTextureSize) +
                "] (0: the model's), got " + std::to_string(options.texture_size));
  }
  if (options.mesh.subdivision_levels < 0 ||
      options.mesh.subdivision_levels > postprocess::kMaxSubdivisionLevels) {
    throw Error("subdivision levels must be in [0, " +
                std::to_string(postprocess::kMaxSubdivisionLevels) + "], got " +
                std::to_string(options.mesh.subdivision_levels));
  }
}

ReconstructionOutput write_reconstruction(StagingFolder& staging, const Mesh& template_mesh,
                                          const inversion::InversionResult& result,
                                          const inversion::InversionOptions& options,
                                          const std::string& photo, const ModelIdentity& model,
                                          const ReconstructionOutputOptions& output_options,
                                          const inversion::DirectFitOptions* no_prior) {
  validate(output_options);
  ReconstructionOutput output;
  output.mesh = template_mesh;
  set_mesh_vertices(output.mesh, result.vertices);
  output.mesh_checks = postprocess::postprocess(output.mesh, output_options.mesh);
  Image texture = image_from_texture(result.texture);
  if (output_options.texture_size > 0) {
    texture = resize_image(texture, output_options.texture_size, output_options.texture_size);
  }
  write_textured_mesh(staging.file("mesh.obj"), output.mesh, texture);
  write_textured_mesh(staging.file("mesh.ply"), output.mesh, texture);

  const MeshArrays arrays = extract_mesh_arrays(output.mesh);
  render::RenderSettings settings;
  settings.width = settings.height = options.image_size;
  settings.threads = options.threads;
  const std::vector<Image> views = render::render_centred_views(
      arrays, result.texture, settings, render::photo_turntable_cameras(result.camera));
  write_image(staging.file("turntable.png"), contact_sheet(views, kTurntableColumns));
  write_image(staging.file("overlay.png"), overlay_picture(result));
  write_camera_json(staging.file("camera.json"), result.camera);
  if (result.z.size() > 0) {
    write_npy(staging.file("z.npy"),
              {{1, size_t(result.z.size())},
               std::vector<float>(result.z.data(), result.z.data() + result.z.size())});
  }
  {
    std::ofstream svg(staging.file("loss.svg"));
    svg << plot::loss_curves_svg(result.stages, options.losses);
    // report.json last: its presence marks a finished item for `reconstruct --batch`.
    std::ofstream report(staging.file("report.json"));
    const SelfIntersectionRecord self_intersections =
        self_intersection_record(template_mesh, result, output.mesh_checks);
    report << reconstruction_report_json(result, options, photo, model, output.mesh_checks,
                                         output_options.mesh, no_prior, &self_intersections);
    if (!svg || !report) throw file_error(staging.output().string(), "cannot write the report");
  }
  output.mesh_path = (staging.output() / "mesh.obj").string();
  output.texture_path = (staging.output() / "mesh.png").string();
  output.report_path = (staging.output() / "report.json").string();
  return output;
}

}  // namespace meshinv::reconstruction
