#include "core/reconstruction/reconstruction_files.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/inversion/prepare_photo.h"
#include "core/plot/loss_curves_svg.h"
#include "core/reconstruction/overlay.h"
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

using Json = nlohmann::ordered_json;

// report.json's "frame": the written mesh's frame and the camera that camera.json holds for it.
Json frame_json(OutputFrame frame, const prior::ModelAxes& axes, const Eigen::Quaternionf& rotation,
                const WeakPerspectiveCamera<float>& camera) {
  const Eigen::Vector4f& q = camera.quaternion;
  return {{"name", output_frame_name(frame)},
          {"model_up_axis", prior::axis_name(axes.up)},
          {"model_front_axis", prior::axis_name(axes.front)},
          {"rotation_from_canonical", {rotation.w(), rotation.x(), rotation.y(), rotation.z()}},
          {"camera",
           {{"scale", camera.scale},
            {"translation", {camera.tx, camera.ty}},
            {"rotation", {q[0], q[1], q[2], q[3]}}}}};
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
           "overlay.png", "camera.json", "z.npy", "loss.svg", "mask.png", "report.json"},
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
                                          const inversion::DirectFitOptions* no_prior,
                                          const MaskOrigin* mask_origin) {
  validate(output_options);
  ReconstructionOutput output;
  output.mesh = template_mesh;
  set_mesh_vertices(output.mesh, result.vertices);
  output.mesh_checks = postprocess::postprocess(output.mesh, output_options.mesh);
  PhotoTexture texture = output_texture(template_mesh, result, options, original, output_options);
  texture.summary.requested = output_options.texture;
  const Image texture_image = image_from_texture(texture.texture);
  if (!texture.sources.pixels.empty()) {
    write_image(staging.file("texture_sources.png"), texture.sources);
  }
  output.texture = std::move(texture.texture);
  output.texture_summary = texture.summary;
  // Rendered in the model's canonical frame, where the solved camera applies.
  const MeshArrays arrays = extract_mesh_arrays(output.mesh);
  output.input_view = render_input_view(arrays, output.texture, result, options);
  const Eigen::Quaternionf rotation =
      output_frame_rotation(output_options.frame, model.config.axes, result.camera);
  const WeakPerspectiveCamera<float> written_camera =
      camera_in_output_frame(result.camera, rotation);
  rotate_mesh(output.mesh, rotation);
  write_textured_mesh(staging.file("mesh.obj"), output.mesh, texture_image);
  write_textured_mesh(staging.file("mesh.ply"), output.mesh, texture_image);

  render::RenderSettings settings;
  settings.width = settings.height = options.image_size;
  settings.threads = options.threads;
  const std::vector<Image> views = render::render_centred_views(
      arrays, output.texture, settings, render::photo_turntable_cameras(result.camera));
  write_image(staging.file("turntable.png"), contact_sheet(views, kTurntableColumns));
  write_image(staging.file("overlay.png"),
              overlay_picture(result.input.image, result.input.mask, output.input_view));
  write_camera_json(staging.file("camera.json"), written_camera);
  if (mask_origin && mask_origin->source == MaskSource::segmented) {
    write_image(staging.file("mask.png"), original.mask);
  }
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
    Json json = reconstruction_report_json(result, options, photo, model, output.mesh_checks,
                                           output_options.mesh, no_prior, &output.texture_summary,
                                           &self_intersections);
    json["frame"] = frame_json(output_options.frame, model.config.axes, rotation, written_camera);
    json["input_view"] = input_view_json(output.input_view.fidelity);
    if (mask_origin) add_mask_origin_json(json, *mask_origin);
    report << json.dump(2) << "\n";
    if (!svg || !report) throw file_error(staging.output().string(), "cannot write the report");
  }
  output.mesh_path = (staging.output() / "mesh.obj").string();
  output.texture_path = (staging.output() / "mesh.png").string();
  output.report_path = (staging.output() / "report.json").string();
  return output;
}

}  // namespace meshinv::reconstruction
