#include "core/reconstruction/reconstruction_files.h"

#include <fstream>
#include <vector>

#include "core/inversion/prepare_photo.h"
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

// The texture that mesh.png holds and the renderer shows, with its picture of sources for the
// photo texture (an empty image for the generated one).
PhotoTexture output_texture(const Mesh& template_mesh, const inversion::InversionResult& result,
                            const inversion::InversionOptions& options,
                            const PhotoAndMask& original,
                            const ReconstructionOutputOptions& output_options) {
  if (output_options.texture == TextureSource::photo) {
    PhotoTextureInput input;
    input.template_mesh = &template_mesh;
    input.vertices = result.vertices;
    input.camera = result.camera;
    input.quaternion_mode = options.quaternion_mode;
    input.photo = &original.photo;
    input.mask = &original.mask;
    input.window = inversion::crop_window(result.input);
    input.generated = &result.texture;
    const int size =
        output_options.texture_size > 0 ? output_options.texture_size : kDefaultPhotoTextureSize;
    return photo_texture(input, size);
  }
  PhotoTexture generated;
  generated.texture = result.texture;
  if (output_options.texture_size > 0) {
    generated.texture =
        texture_from_image(resize_image(image_from_texture(result.texture),
                                        output_options.texture_size, output_options.texture_size));
  }
  generated.summary.requested = generated.summary.written = TextureSource::generated;
  generated.summary.size = generated.texture.width;
  return generated;
}

}  // namespace

FolderContents reconstruction_folder_contents() {
  return {{"mesh.obj", "mesh.mtl", "mesh.png", "mesh.ply", "texture_sources.png", "turntable.png",
           "overlay.png", "camera.json", "z.npy", "loss.svg", "report.json"},
          "report.json"};
}

void validate(const ReconstructionOutputOptions& options) {
  if (options.texture_size < 0 || options.texture_size > kMaxTextureSize) {
    throw Error("texture size must be in [0, " + std::to_string(kMaxTextureSize) +
                "] (0: the model's), got " + std::to_string(options.texture_size));
  }
  if (options.texture == TextureSource::photo && options.texture_size % 2 != 0) {
    throw Error(
        "the photo texture needs an even texture size (its mirror texels are exact then), "
        "got " +
        std::to_string(options.texture_size));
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
                                          const std::string& photo, const PhotoAndMask& original,
                                          const ModelIdentity& model,
                                          const ReconstructionOutputOptions& output_options,
                                          const inversion::DirectFitOptions* no_prior) {
  validate(output_options);
  ReconstructionOutput output;
  output.mesh = template_mesh;
  set_mesh_vertices(output.mesh, result.vertices);
  output.mesh_checks = postprocess::postprocess(output.mesh, output_options.mesh);
  PhotoTexture texture = output_texture(template_mesh, result, options, original, output_options);
  texture.summary.requested = output_options.texture;
  const Image texture_image = image_from_texture(texture.texture);
  write_textured_mesh(staging.file("mesh.obj"), output.mesh, texture_image);
  write_textured_mesh(staging.file("mesh.ply"), output.mesh, texture_image);
  if (!texture.sources.pixels.empty()) {
    write_image(staging.file("texture_sources.png"), texture.sources);
  }
  output.texture = std::move(texture.texture);
  output.texture_summary = texture.summary;

  const MeshArrays arrays = extract_mesh_arrays(output.mesh);
  render::RenderSettings settings;
  settings.width = settings.height = options.image_size;
  settings.threads = options.threads;
  const std::vector<Image> views = render::render_centred_views(
      arrays, output.texture, settings, render::photo_turntable_cameras(result.camera));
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
    report << reconstruction_report_json(result, options, photo, model, output.mesh_checks,
                                         output_options.mesh, no_prior, &output.texture_summary);
    if (!svg || !report) throw file_error(staging.output().string(), "cannot write the report");
  }
  output.mesh_path = (staging.output() / "mesh.obj").string();
  output.texture_path = (staging.output() / "mesh.png").string();
  output.report_path = (staging.output() / "report.json").string();
  return output;
}

}  // namespace meshinv::reconstruction
