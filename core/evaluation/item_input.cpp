#include "core/evaluation/item_input.h"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "geometry/camera_json.h"
#include "geometry/error.h"
#include "geometry/mesh_io.h"
#include "geometry/texture_image.h"

namespace meshinv::evaluation {

namespace {

namespace fs = std::filesystem;

// Runs `read` for the file `path`: a failure that is not a meshinv::Error (std::bad_alloc from a
// header claiming a huge image, std::ios_base::failure from a folder, ...) becomes one that names
// the file (finding F1), so that the row is skipped with its cause.
template <typename Read>
auto read_file(const std::string& path, Read read) {
  try {
    return read();
  } catch (const Error&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw file_error(path, "cannot be read: out of memory (std::bad_alloc)");
  } catch (const std::exception& error) {
    throw file_error(path, std::string("cannot be read: ") + error.what());
  }
}

}  // namespace

void check_ground_truth_vertices(const std::string& path, const MatrixX3fR& vertices) {
  constexpr char kAxes[] = "xyz";
  for (Eigen::Index v = 0; v < vertices.rows(); ++v) {
    for (Eigen::Index axis = 0; axis < 3; ++axis) {
      const float value = vertices(v, axis);
      if (std::isfinite(value) && std::abs(value) <= kMaxGroundTruthCoordinate) continue;
      std::ostringstream problem;
      problem << "vertex " << v << " has " << kAxes[axis] << " = " << value
              << (std::isfinite(value) ? ", beyond ±1e6 (a ground-truth mesh is in the canonical "
                                         "frame, largest half-extent 1)"
                                       : ": the coordinates must be finite");
      throw file_error(path, problem.str());
    }
  }
}

ItemInput read_item_input(const std::string& root, const dataset::DatasetRow& row) {
  if (row.gt_mesh.empty()) throw Error("the row has no gt_mesh");
  const std::string photo = (fs::path(root) / row.photo).string();
  const std::string mask = (fs::path(root) / row.mask).string();
  const std::string camera = (fs::path(root) / row.camera).string();
  const std::string mesh_path = (fs::path(root) / row.gt_mesh).string();
  ItemInput input;
  // One reader takes both: a failure of either names the pair.
  input.photo =
      read_file(photo + " (mask " + mask + ")", [&] { return read_photo_and_mask(photo, mask); });
  input.truth.camera = read_file(camera, [&] { return read_camera_json(camera); });
  const MeshFile file = read_file(mesh_path, [&] { return read_mesh(mesh_path); });
  if (!file.has_wedge_uvs) throw file_error(mesh_path, "has no texture coordinates");
  if (file.texture_file.empty()) throw file_error(mesh_path, "names no texture");
  input.truth.mesh = extract_mesh_arrays(file.mesh);
  check_ground_truth_vertices(mesh_path, input.truth.mesh.vertices);
  const std::string texture = (fs::path(mesh_path).parent_path() / file.texture_file).string();
  input.truth.texture = texture_from_image(read_file(texture, [&] { return read_image(texture); }));
  input.truth.mask = input.photo.mask;
  return input;
}

}  // namespace meshinv::evaluation
