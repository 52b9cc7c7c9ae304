#include "core/train/pseudogt_dataset.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>
#include <random>

#include "core/pseudogt/mesh_map_file.h"
#include "core/pseudogt/pseudogt_set.h"
#include "core/train/seeding.h"
#include "geometry/camera_json.h"
#include "geometry/error.h"
#include "geometry/image_io.h"

namespace meshinv::train {
namespace {

constexpr float kAlphaTolerance = 1e-3f;  // 8-bit alpha: exactly 0 or 1 after scaling

std::vector<int> epoch_permutation(int item_count, uint64_t seed, int64_t epoch) {
  std::vector<int> order(static_cast<size_t>(item_count));
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 rng(derived_seed(seed, uint64_t(epoch)));
  // Fisher–Yates with our own index draw: std::shuffle's use of the engine is up to the library.
  for (size_t i = order.size(); i > 1; --i) {
    const size_t j = size_t(rng() % i);
    std::swap(order[i - 1], order[j]);
  }
  return order;
}

}  // namespace

PseudoGtDataset::PseudoGtDataset(const std::string& folder) : folder_(folder) {
  const std::string path = (std::filesystem::path(folder) / "manifest.csv").string();
  const auto resolve = [&](const std::string& relative, const std::string& column, int line) {
    const std::string full = (std::filesystem::path(folder) / relative).string();
    if (!std::filesystem::is_regular_file(full)) {
      throw file_error(path, "line " + std::to_string(line) + ": " + column + " file " + full +
                                 " does not exist");
    }
    return full;
  };
  for (const pseudogt::PseudoGtRow& row : pseudogt::read_pseudogt_manifest(path)) {
    if (!row.ok) continue;
    Item item;
    item.id = row.id;
    item.class_index = row.class_index;
    item.texture = resolve(row.texture, "texture", row.line);
    item.mesh_map = resolve(row.mesh_map, "mesh_map", row.line);
    item.camera = resolve(row.camera, "camera", row.line);
    item.photo = resolve(row.photo, "photo", row.line);
    item.mask = resolve(row.mask, "mask", row.line);
    class_count_ = std::max<int>(class_count_, int(item.class_index) + 1);
    items_.push_back(std::move(item));
  }
  if (items_.empty()) throw file_error(path, "no item with status ok");
  const Image first = read_image(items_.front().texture);
  if (first.width != first.height || first.width < 8) {
    throw file_error(items_.front().texture, "texture must be square, got " +
                                                 std::to_string(first.width) + "x" +
                                                 std::to_string(first.height));
  }
  texture_resolution_ = first.width;
}

PseudoGtSample PseudoGtDataset::load(int index, int image_size) const {
  const Item& item = items_.at(size_t(index));
  PseudoGtSample sample;
  sample.id = item.id;
  sample.class_index = item.class_index;

  const Image texture = read_image(item.texture);
  const int t = texture_resolution_;
  if (texture.width != t || texture.height != t || texture.channels != 4) {
    throw file_error(item.texture, "texture must be RGBA " + std::to_string(t) + "x" +
                                       std::to_string(t) + " like the rest of the set, got " +
                                       std::to_string(texture.width) + "x" +
                                       std::to_string(texture.height) + " with " +
                                       std::to_string(texture.channels) + " channels");
  }
  sample.texture = PlanarMap(3, t, t);
  sample.alpha = PlanarMap(1, t, t);
  for (int y = 0; y < t; ++y) {
    for (int x = 0; x < t; ++x) {
      const float a = texture.at(x, y, 3);
      if (std::abs(a) > kAlphaTolerance && std::abs(a - 1.0f) > kAlphaTolerance) {
        throw file_error(item.texture, "alpha must be 0 (not visible) or 255 (visible), got " +
                                           std::to_string(int(std::lround(a * 255))) +
                                           " at texel (" + std::to_string(x) + ", " +
                                           std::to_string(y) + ")");
      }
      const float visible = a > 0.5f ? 1.0f : 0.0f;
      sample.alpha.at(0, y, x) = visible;
      for (int c = 0; c < 3; ++c)
        sample.texture.at(c, y, x) = visible * (2 * texture.at(x, y, c) - 1);
    }
  }

  sample.mesh_map = pseudogt::read_mesh_map(item.mesh_map);

  sample.camera = read_camera_json(item.camera);
  if (!sample.camera.to_vector().allFinite()) {
    throw file_error(item.camera, "camera is not finite");
  }

  const Image photo = read_image(item.photo);
  const Image mask = read_mask(item.mask);
  if (photo.width != photo.height) {
    throw file_error(item.photo,
                     "photo must be square (the camera maps onto its NDC square), got " +
                         std::to_string(photo.width) + "x" + std::to_string(photo.height));
  }
  if (mask.width != photo.width || mask.height != photo.height) {
    throw file_error(item.mask, "mask is " + std::to_string(mask.width) + "x" +
                                    std::to_string(mask.height) + ", its photo " +
                                    std::to_string(photo.width) + "x" +
                                    std::to_string(photo.height));
  }
  // Nearest resizing, as the reference's F.interpolate of the real image (method-reference §2.3).
  sample.photo = PlanarMap(3, image_size, image_size);
  for (int y = 0; y < image_size; ++y) {
    const int sy = std::min(photo.height - 1, int(int64_t(y) * photo.height / image_size));
    for (int x = 0; x < image_size; ++x) {
      const int sx = std::min(photo.width - 1, int(int64_t(x) * photo.width / image_size));
      const float m = mask.at(sx, sy, 0) > kMaskThreshold ? 1.0f : 0.0f;
      for (int c = 0; c < 3; ++c) {
        const float value = photo.at(sx, sy, std::min(c, photo.channels - 1));
        sample.photo.at(c, y, x) = m * (2 * value - 1);
      }
    }
  }
  return sample;
}

std::vector<int> batch_indices(int item_count, int batch_size, uint64_t seed, int64_t batch) {
  if (item_count < 1 || batch_size < 1) throw Error("batch_indices: empty set or batch");
  std::vector<int> result;
  int64_t position = batch * batch_size;
  int64_t epoch = -1;
  std::vector<int> order;
  for (int i = 0; i < batch_size; ++i, ++position) {
    const int64_t e = position / item_count;
    if (e != epoch) order = epoch_permutation(item_count, seed, epoch = e);
    result.push_back(order[size_t(position % item_count)]);
  }
  return result;
}

int64_t batch_epoch(int item_count, int batch_size, int64_t batch) {
  return batch * batch_size / item_count;
}

}  // namespace meshinv::train
