#pragma once
// A pseudo-ground-truth set as `meshinv pseudogt` writes it (core/pseudogt/pseudogt_set.h: the
// manifest, its rows with status `skipped` not used, and per item an RGBA texture in the
// generator's full UV layout, a 3×32×32 mesh map, a camera, and the photo and mask for the
// PatchGAN), loaded for training.
// Every problem is a meshinv::Error naming the file and what is wrong.
//
// Batches draw consecutive entries of a stream of per-epoch permutations of the items, each
// permutation fixed by (seed, epoch): batch k is a function of k alone, which is what makes a
// resumed training see the same data as an uninterrupted one.
#include <cstdint>
#include <string>
#include <vector>

#include "geometry/camera.h"
#include "geometry/planar_map.h"

namespace meshinv::train {

struct PseudoGtSample {
  std::string id;
  int64_t class_index = 0;
  PlanarMap texture;   // 3 × T × T, photo colour in [−1, 1] where visible, 0 elsewhere
  PlanarMap alpha;     // 1 × T × T, 1 visible, 0 not
  PlanarMap mesh_map;  // 3 × 32 × 32
  WeakPerspectiveCamera<float> camera;
  PlanarMap photo;  // 3 × S × S: (2·photo − 1)·mask, resized (nearest) to the requested S
};

class PseudoGtDataset {
 public:
  // Reads and checks the manifest (header, fields, class indices, that every referenced file
  // exists) and the first texture's size, which every item must share. Throws when no row is ok.
  explicit PseudoGtDataset(const std::string& folder);

  int size() const { return int(items_.size()); }
  int texture_resolution() const { return texture_resolution_; }
  // 1 + the largest class index.
  int class_count() const { return class_count_; }
  const std::string& folder() const { return folder_; }
  const std::string& id(int index) const { return items_.at(size_t(index)).id; }

  // Reads item `index` with its photo at `image_size`², checking every file's content: texture
  // RGBA at the set's resolution with alpha 0 or 255, mesh map shape and finiteness, camera,
  // square photo with a mask of the same size.
  PseudoGtSample load(int index, int image_size) const;

 private:
  struct Item {
    std::string id;
    int64_t class_index;
    std::string texture, mesh_map, camera, photo, mask;  // absolute paths
  };
  std::string folder_;
  std::vector<Item> items_;
  int texture_resolution_ = 0;
  int class_count_ = 0;
};

// The item indices of batch `batch` (0, 1, …) of `batch_size` items, and the epoch of its first
// item, for a set of `item_count` items shuffled per epoch with `seed`.
std::vector<int> batch_indices(int item_count, int batch_size, uint64_t seed, int64_t batch);
// The epoch the first item of batch `batch` belongs to (⌊batch·B / item_count⌋).
int64_t batch_epoch(int item_count, int batch_size, int64_t batch);

}  // namespace meshinv::train
