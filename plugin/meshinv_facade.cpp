// The facade over meshinv for the MeshLab plugin (meshinv_facade.h): the same steps as
// `meshinv reconstruct` for one photo, through the same library (core/reconstruction).
#include "plugin/meshinv_facade.h"

#include <algorithm>
#include <array>
#include <cstdarg>
#include <cstdio>
#include <filesystem>
#include <new>
#include <optional>

#include "core/inversion/inverter.h"
#include "core/prior/generator_file.h"
#include "core/reconstruction/default_model.h"
#include "core/reconstruction/file_hash.h"
#include "core/reconstruction/reconstruction_files.h"
#include "geometry/camera_json.h"
#include "geometry/error.h"
#include "geometry/image_io.h"
#include "geometry/mesh_arrays.h"
#include "geometry/texture_projection.h"

namespace meshinv::facade {
namespace {

namespace fs = std::filesystem;

// Thrown from the inversion's progress callback when the host asks to stop; the inverter calls
// it outside its parallel regions, so it unwinds normally.
struct Cancelled {};

// Percentages of the steps around the inversion; the inversion gets the range between.
constexpr int kModelLoaded = 3, kInversionDone = 95;

// Maps the inversion's phases to one never-decreasing percentage, each phase weighted by its
// cost in objective evaluations (a stage iteration is a forward and a backward pass).
class ProgressMeter {
 public:
  ProgressMeter(const ProgressFunction& report, const inversion::InversionOptions& options,
                bool estimates_camera)
      : report_(report) {
    if (estimates_camera) add("camera", options.camera_search.refine_iterations);
    add("init", options.init_samples);
    for (size_t k = 0; k < options.iterations.size(); ++k) {
      add("stage " + std::to_string(k + 1), 2.0 * options.iterations[k]);
    }
  }

  // Reports `percent` with `what`; throws Cancelled when the host says stop.
  void report(int percent, const std::string& what) {
    percent = std::clamp(percent, last_percent_, 100);
    if (percent == last_percent_ && what == last_what_) return;
    last_percent_ = percent;
    last_what_ = what;
    if (report_ && !report_(percent, what)) throw Cancelled{};
  }

  void operator()(const inversion::Progress& p) {
    double before = 0, weight = 0;
    for (const Phase& phase : phases_) {
      if (phase.name == p.phase) {
        weight = phase.weight;
        break;
      }
      before += phase.weight;
    }
    const double fraction = p.steps > 0 ? double(p.step) / p.steps : 1.0;
    const double done = total_ > 0 ? (before + fraction * weight) / total_ : 1.0;
    const int percent = kModelLoaded + int(done * (kInversionDone - kModelLoaded));
    report(percent, p.phase == "init"     ? "choosing z among the candidates"
                    : p.phase == "camera" ? "estimating the camera from the mask"
                                          : "optimising z and the camera, " + p.phase);
  }

 private:
  struct Phase {
    std::string name;
    double weight;
  };
  void add(const std::string& name, double weight) {
    phases_.push_back({name, weight});
    total_ += weight;
  }

  const ProgressFunction& report_;
  std::vector<Phase> phases_;
  double total_ = 0;
  int last_percent_ = 0;
  std::string last_what_;
};

__attribute__((format(printf, 1, 2))) std::string format(const char* pattern, ...) {
  char text[256];
  va_list values;
  va_start(values, pattern);
  std::vsnprintf(text, sizeof text, pattern, values);
  va_end(values);
  return text;
}

TexturedMesh textured_mesh(const Mesh& mesh, const std::string& texture_path) {
  const MeshArrays arrays = extract_mesh_arrays(mesh);
  TexturedMesh out;
  out.vertices.assign(arrays.vertices.data(), arrays.vertices.data() + arrays.vertices.size());
  out.faces.assign(arrays.faces.data(), arrays.faces.data() + arrays.faces.size());
  out.wedge_uvs.reserve(size_t(arrays.face_uvs.size()) * 2);
  for (Eigen::Index f = 0; f < arrays.face_uvs.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      out.wedge_uvs.push_back(arrays.uvs(arrays.face_uvs(f, k), 0));
      out.wedge_uvs.push_back(arrays.uvs(arrays.face_uvs(f, k), 1));
    }
  }
  out.texture_path = fs::absolute(texture_path).lexically_normal().string();
  return out;
}

std::vector<std::string> summary_lines(const inversion::InversionResult& r,
                                       const reconstruction::ReconstructionOutput& written,
                                       const std::string& folder) {
  const postprocess::MeshChecks& m = written.mesh_checks.output;
  const inversion::LossTerms& loss = r.final_losses;
  std::vector<std::string> lines = {
      format("mask IoU %.4f (render vs the pre-processed mask)", r.mask_iou),
      format("final loss %.5g: Chamfer mask %.5g, Chamfer texture %.5g, latent %.5g", loss.total,
             loss.chamfer_mask, loss.chamfer_texture_pixel, loss.latent),
      std::string("camera ") + (r.camera_estimate ? "estimated from the mask" : "given") +
          format(": scale %.4f, translation (%.4f, %.4f)", r.camera.scale, r.camera.tx,
                 r.camera.ty),
      format("z: best of %d candidates", r.init_samples) +
          (r.class_index >= 0 ? format(", class %lld", static_cast<long long>(r.class_index))
                              : std::string()),
      format("time %.1f s (camera %.1f s, z candidates %.1f s, optimisation %.1f s)",
             r.timings.total, r.timings.camera, r.timings.initialisation, r.timings.optimisation),
      format("mesh: %d vertices, %d faces", m.vertices, m.faces) +
          (m.closed ? ", closed" : ", not closed") +
          (m.two_manifold ? ", 2-manifold" : ", not 2-manifold") +
          (m.self_intersecting ? format(", %d self-intersections", m.self_intersections)
                               : ", no self-intersection"),
      "files in " + folder + " (report.json, turntable.png, overlay.png, loss.svg, mesh.obj)",
  };
  for (const std::string& warning : r.warnings) lines.push_back("warning: " + warning);
  for (const std::string& warning : written.mesh_checks.warnings) {
    lines.push_back("warning: output mesh: " + warning);
  }
  return lines;
}

std::optional<std::int64_t> class_for(const ReconstructRequest& request,
                                      const prior::GeneratorConfig& config) {
  if (request.class_index >= 0) return request.class_index;
  if (config.class_count == 1) return 0;  // nothing to choose
  if (config.class_count > 1) {
    throw Error("the model is class-conditional: set the class in [0, " +
                std::to_string(config.class_count) + ")");
  }
  return std::nullopt;
}

void reconstruct(const ReconstructRequest& request, const ProgressFunction& progress,
                 ReconstructResult& out) {
  inversion::InversionOptions options;
  reconstruction::ReconstructionOutputOptions output_options;
  if (request.photo.empty()) throw Error("no photo given");
  if (request.seed < 0) throw Error("the seed must be ≥ 0");
  if (request.init_samples < 0) throw Error("the number of z candidates must be ≥ 0");
  options.seed = std::uint64_t(request.seed);
  options.init_samples = request.init_samples;
  try {
    options.iterations = inversion::parse_stage_iterations(request.iterations);
  } catch (const Error& error) {
    throw Error(std::string("iterations per stage: ") + error.what());
  }
  inversion::validate(options);
  output_options.mesh.subdivision_levels = request.subdivision_levels;
  if (request.sqrt3_subdivision) output_options.mesh.scheme = postprocess::SubdivisionScheme::sqrt3;
  output_options.texture_size = request.texture_size;
  reconstruction::validate(output_options);

  ProgressMeter meter(progress, options, request.camera.empty());
  meter.report(0, "reading the photo and the mask");
  const std::optional<std::string> mask_path =
      request.mask.empty() ? std::nullopt : std::optional<std::string>(request.mask);
  const PhotoAndMask input = read_photo_and_mask(request.photo, mask_path);
  std::optional<WeakPerspectiveCamera<float>> camera;
  if (!request.camera.empty()) camera = read_camera_json(request.camera);
  try {
    inversion::prepare_photo(input.photo, input.mask, options.image_size);
  } catch (const Error& error) {
    throw file_error(mask_path.value_or(request.photo), error.what());
  }

  meter.report(1, "loading the model");
  reconstruction::ModelIdentity model;
  model.path = request.model.empty() ? reconstruction::default_model_path() : request.model;
  model.hash = reconstruction::file_hash(model.path);
  std::unique_ptr<prior::Generator> generator = prior::load_generator(model.path);
  model.config = generator->config();
  const std::optional<std::int64_t> class_index = class_for(request, model.config);

  out.output_folder =
      request.output_folder.empty() ? default_output_folder(request.photo) : request.output_folder;
  reconstruction::StagingFolder staging(out.output_folder);
  inversion::Inverter inverter(std::move(generator), options);
  meter.report(kModelLoaded, "inverting");
  const inversion::InversionResult result =
      inverter.invert(input.photo, input.mask, class_index, camera, std::ref(meter));

  meter.report(kInversionDone, "writing the mesh, the texture and the report");
  const reconstruction::ReconstructionOutput written = reconstruction::write_reconstruction(
      staging, inverter.template_mesh(), result, options, request.photo, model, output_options);
  out.mesh = textured_mesh(written.mesh, written.texture_path);
  out.mesh_file =
      fs::absolute(fs::path(out.output_folder) / "mesh.ply").lexically_normal().string();
  out.summary = summary_lines(result, written, out.output_folder);
  meter.report(100, "done");
}

// An OpenMesh mesh of plain arrays, each corner's UV on the halfedge pointing to its vertex.
Mesh mesh_from_arrays(const TexturedMesh& in) {
  if (in.vertices.size() % 3 != 0 || in.faces.size() % 3 != 0 ||
      in.wedge_uvs.size() != in.faces.size() * 2) {
    throw Error("the mesh arrays disagree in size (3 per vertex, 3 per face, 6 UVs per face)");
  }
  if (in.faces.empty()) throw Error("the mesh has no faces");
  Mesh mesh;
  std::vector<Mesh::VertexHandle> handles;
  handles.reserve(in.vertices.size() / 3);
  for (size_t v = 0; v < in.vertices.size(); v += 3) {
    handles.push_back(mesh.add_vertex({in.vertices[v], in.vertices[v + 1], in.vertices[v + 2]}));
  }
  for (size_t f = 0; f < in.faces.size() / 3; ++f) {
    std::array<Mesh::VertexHandle, 3> corners;
    for (int k = 0; k < 3; ++k) {
      const int index = in.faces[3 * f + size_t(k)];
      if (index < 0 || size_t(index) >= handles.size()) {
        throw Error("face " + std::to_string(f) + " names vertex " + std::to_string(index) +
                    " of " + std::to_string(handles.size()));
      }
      corners[size_t(k)] = handles[size_t(index)];
    }
    const Mesh::FaceHandle face = mesh.add_face(corners[0], corners[1], corners[2]);
    if (!face.is_valid()) {
      throw Error("face " + std::to_string(f) +
                  " makes the mesh non-manifold (clean it first, e.g. Filters > Cleaning and "
                  "Repairing)");
    }
    for (Mesh::FaceHalfedgeIter h = mesh.fh_iter(face); h.is_valid(); ++h) {
      const Mesh::VertexHandle to = mesh.to_vertex_handle(*h);
      for (int k = 0; k < 3; ++k) {
        if (corners[size_t(k)] != to) continue;
        mesh.set_texcoord2D(
            *h, {in.wedge_uvs[6 * f + 2 * size_t(k)], in.wedge_uvs[6 * f + 2 * size_t(k) + 1]});
      }
    }
  }
  mesh.update_normals();
  return mesh;
}

void project(const ProjectRequest& request, const ProgressFunction& progress, ProjectResult& out) {
  auto report = [&](int percent, const std::string& what) {
    if (progress && !progress(percent, what)) throw Cancelled{};
  };
  if (request.photo.empty()) throw Error("no photo given");
  if (request.camera.empty())
    throw Error("no camera given: the projection needs the photo's camera");
  if (request.texture_size < 2 || request.texture_size > reconstruction::kMaxTextureSize) {
    throw Error("texture size must be in [2, " + std::to_string(reconstruction::kMaxTextureSize) +
                "], got " + std::to_string(request.texture_size));
  }
  report(0, "reading the photo, the mask and the camera");
  const std::optional<std::string> mask_path =
      request.mask.empty() ? std::nullopt : std::optional<std::string>(request.mask);
  const PhotoAndMask input = read_photo_and_mask(request.photo, mask_path);
  const WeakPerspectiveCamera<float> camera = read_camera_json(request.camera);
  const Mesh mesh = mesh_from_arrays(request.mesh);
  report(10, "projecting the photo onto the texture (Embree visibility)");
  TextureProjectionOptions options;
  options.width = options.height = request.texture_size;
  const ProjectedTexture projected =
      project_photo_to_texture(mesh, camera, input.photo, input.mask, options);
  report(90, "writing the texture");
  const std::string path = request.output_texture.empty() ? default_projection_path(request.photo)
                                                          : request.output_texture;
  write_image(path, projected.texture);
  out.texture_path = fs::absolute(path).lexically_normal().string();
  out.visible_fraction = projected.visible_fraction();
  out.summary = {
      format("visible fraction %.4f: %d of the %d texels inside the UV atlas take the photo's "
             "colour (%d seen, the rest outside the mask)",
             out.visible_fraction, projected.filled_texels, projected.covered_texels,
             projected.visible_texels),
      format("texture %dx%d RGBA (alpha 255 = seen): ", request.texture_size,
             request.texture_size) +
          out.texture_path,
  };
  report(100, "done");
}

// Runs `work`; whatever it throws becomes the error message (empty: it succeeded), so no exception
// reaches MeshLab.
template <class Work>
std::string error_of(Work&& work) noexcept {
  try {
    work();
    return std::string();
  } catch (const Cancelled&) {
    return "cancelled";
  } catch (const std::bad_alloc&) {
    return "out of memory";
  } catch (const std::exception& error) {
    return error.what();
  } catch (...) {
    return "unexpected error";
  }
}

}  // namespace

ProjectResult project_photo_onto_mesh(const ProjectRequest& request,
                                      const ProgressFunction& progress) noexcept {
  ProjectResult result;
  result.error = error_of([&] { project(request, progress, result); });
  if (!result.error.empty()) {
    result.texture_path.clear();
    result.summary.clear();
  }
  return result;
}

ReconstructResult reconstruct_textured_mesh(const ReconstructRequest& request,
                                            const ProgressFunction& progress) noexcept {
  ReconstructResult result;
  result.error = error_of([&] { reconstruct(request, progress, result); });
  if (!result.error.empty()) {
    result.mesh = TexturedMesh();
    result.mesh_file.clear();
    result.summary.clear();
  }
  return result;
}

std::string default_model_path(std::string& error) noexcept {
  try {
    error.clear();
    return reconstruction::default_model_path();
  } catch (const std::exception& e) {
    error = e.what();
  } catch (...) {
    error = "unexpected error";
  }
  return std::string();
}

std::string default_projection_path(const std::string& photo) noexcept {
  try {
    const fs::path path(photo);
    return (path.parent_path() / (path.stem().string() + "_projected.png")).string();
  } catch (...) {
    return std::string();  // only out of memory; writing to "" then reports it
  }
}

std::string default_output_folder(const std::string& photo) noexcept {
  try {
    const fs::path path(photo);
    return (path.parent_path() / (path.stem().string() + "_meshinv")).string();
  } catch (...) {
    return std::string();  // only out of memory; the caller's folder check then reports it
  }
}

}  // namespace meshinv::facade
