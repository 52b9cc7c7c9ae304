#pragma once
// What the MeshLab plugin sees of meshinv: plain data in and out, C++14 (MeshLab 2020.09 builds
// its plugins as gnu++14 and this header is all the plugin's translation unit includes of ours),
// and no exception ever escapes: each call reports failure as a message a user can act on.
// Implemented in meshinv_facade.cpp (C++17, library meshinv_plugin_facade).
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace meshinv {
namespace facade {

// Called with the work done in percent (0 to 100, never decreasing) and what is being done.
// Returning false cancels the work: the call then fails with "cancelled".
using ProgressFunction = std::function<bool(int percent, const std::string& what)>;

// A triangle mesh with per-corner (wedge) texture coordinates.
struct TexturedMesh {
  std::vector<float> vertices;   // #V·3: x, y, z of each vertex
  std::vector<int> faces;        // #F·3: vertex indices of each face, counter-clockwise
  std::vector<float> wedge_uvs;  // #F·3·2: u, v of each face corner (v = 0 at the image's bottom)
  std::string texture_path;      // absolute path of the texture image; empty if none
};

struct ReconstructRequest {
  std::string photo;  // RGB(A) image file
  // Silhouette image; empty: the photo's alpha channel if not fully opaque, else segmented
  // (core/reconstruction/job_mask.h, the segmenter's default lookup).
  std::string mask;
  std::string model;     // generator model (.safetensors); empty: default_model_path()
  int class_index = -1;  // −1: none (an unconditional model, or a single-class one: 0)
  std::string camera;    // camera JSON of the pre-processed crop; empty: estimated
  // Fine-tune a given camera too (the reference); an estimated one is fine-tuned always.
  bool fine_tune_given_camera = false;
  std::string iterations = "50,50,50,50";  // per stage, 1 to 4 comma-separated counts
  int init_samples = 500;                  // random z candidates scored for the start
  int refine_iterations = 100;  // shape refinement past the prior (0: none, the paper's method)
  std::int64_t seed = 1234;     // of the z candidates and the Chamfer subsampling, ≥ 0
  // VGG-19 relu3_1 weights (tools/convert_vgg.py): the feature-level texture term, the
  // reference's objective; empty: that term is off.
  std::string vgg;
  // Weight of the pixel texture term's photo → render direction (ours, ≥ 0); 0: off, the
  // reference's one direction.
  double reverse_texture_weight = 0;
  int subdivision_levels = 0;
  bool sqrt3_subdivision = false;  // √3 instead of Loop subdivision
  // Side of the written texture in pixels; 0: 512 for the photo texture, the model's otherwise.
  int texture_size = 0;
  bool photo_texture = true;  // the texture from the photo (--texture photo); false: the model's
  // Frame of the written mesh and camera.json: "upright" (y up), "photo" (the solved camera's) or
  // "canonical" (the model's), as `reconstruct --frame` (core/reconstruction/output_frame.h).
  std::string frame = "upright";
  // The generator's products: "fp32", "bf16" (AVX512_BF16 CPUs) or "auto", as `reconstruct
  // --precision` (core/nn/precision.h).
  std::string precision = "auto";
  // End a stage once its loss stops moving, as `reconstruct` does by default; false: every stage
  // runs all its iterations (`--no-early-stop`).
  bool early_stop = true;
  std::string output_folder;  // every output file; empty: default_output_folder(photo)
};

struct ReconstructResult {
  std::string error;  // empty on success
  TexturedMesh mesh;  // the reconstruction, texture_path = <output_folder>/mesh.png
  std::string output_folder;
  std::string mesh_file;  // absolute path of the same mesh as written, <output_folder>/mesh.ply
  // The report's key figures, one line each (mask IoU, losses, camera, timings, mesh checks),
  // then the warnings.
  std::vector<std::string> summary;
  bool ok() const { return error.empty(); }
};

// Inverts the photo into a textured mesh and writes every output of `meshinv reconstruct` into
// the output folder (mesh.obj/.mtl/.png, mesh.ply, report.json, turntable.png, overlay.png, …).
ReconstructResult reconstruct_textured_mesh(
    const ReconstructRequest& request,
    const ProgressFunction& progress = ProgressFunction()) noexcept;

struct ProjectRequest {
  TexturedMesh mesh;   // positions, faces and wedge UVs of the mesh to texture (no texture needed)
  std::string photo;   // RGB(A) image file
  std::string mask;    // silhouette image; empty: the alpha if not fully opaque, else segmented
  std::string camera;  // camera JSON that maps the mesh onto the photo's NDC (required)
  int texture_size = 512;      // side of the projected texture in pixels
  std::string output_texture;  // PNG to write; empty: default_projection_path(photo)
};

struct ProjectResult {
  std::string error;            // empty on success
  std::string texture_path;     // absolute path of the RGBA texture (alpha 255 = seen, 0 = not)
  double visible_fraction = 0;  // filled texels / texels inside the UV atlas
  std::vector<std::string> summary;
  bool ok() const { return error.empty(); }
};

// Projects the photo through the camera onto the mesh's texture atlas, with Embree visibility
// (front-facing, unoccluded, inside the mask): the partial texture of `meshinv pseudogt` for one
// image, written as an RGBA PNG.
ProjectResult project_photo_onto_mesh(
    const ProjectRequest& request, const ProgressFunction& progress = ProgressFunction()) noexcept;

// The bundled model's path, or an empty string with `error` set when there is none.
std::string default_model_path(std::string& error) noexcept;
// Where a photo's reconstruction goes by default: "<photo folder>/<photo stem>_meshinv".
std::string default_output_folder(const std::string& photo) noexcept;
// Where a photo's projected texture goes by default: "<photo folder>/<photo stem>_projected.png".
std::string default_projection_path(const std::string& photo) noexcept;

}  // namespace facade
}  // namespace meshinv
