#pragma once
// The picture a person looks at to judge a GAN (method-reference §7, issue 8): for a few latent
// codes drawn with truncation (0.75 for cars), one row each of the generated texture and
// turntable renders of the generated mesh from several azimuths (core/render/turntable.h).
#include <cstdint>
#include <vector>

#include "core/train/trainable_generator.h"
#include "geometry/image_io.h"
#include "geometry/mesh.h"

namespace meshinv::train {

struct SampleGridOptions {
  int samples = 4;
  int views = 4;        // azimuths 360°·k/views
  int view_size = 128;  // pixels per render (the texture is resized to the same size)
  float truncation = 0.75f;
  uint64_t seed = 0;  // the same seed gives the same codes every time
};

// Folds `generator`'s spectral norms and samples it in inference mode. Classes cycle over
// [0, class_count) for a conditional model.
Image sample_grid(TrainableGenerator& generator, const Mesh& template_mesh,
                  const SampleGridOptions& options);

}  // namespace meshinv::train
