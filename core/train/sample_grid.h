#pragma once
// The picture a person looks at to judge a GAN (method-reference §7, issue 8): for a few latent
// codes drawn with truncation (0.75 for cars), one row each of the generated texture and renders
// of the generated mesh standing upright, seen from several azimuths a little from above, as the
// dataset's cameras see the objects (core/dataset/random_view.h). The evaluation turntable
// (core/render/turntable.h) spins about an axis tilted 30° from the picture's vertical, which
// suits birds but shows a car nose-down in most views.
#include <cstdint>
#include <optional>
#include <vector>

#include "core/prior/generator.h"
#include "core/render/renderer.h"
#include "core/train/trainable_generator.h"
#include "geometry/image_io.h"
#include "geometry/mesh.h"

namespace meshinv::train {

struct SampleGridOptions {
  int samples = 4;
  int views = 4;        // azimuths 360°·k/views: the side, the front, the other side, the back
  int view_size = 128;  // pixels per render (the texture is resized to the same size)
  std::optional<float> truncation = 0.75f;  // none: z ~ N(0, I)
  uint64_t seed = 0;  // the same seed gives the same codes every time
};

inline constexpr float kSampleViewElevationDegrees = 20.0f;

// White-background renders of `mesh` (object-space vertices, up = +z, front = +y) at azimuths
// 360°·k/views and kSampleViewElevationDegrees, centred on the vertices' mean at the turntable's
// scale.
std::vector<Image> sample_views(const MeshArrays& mesh, const PlanarMap& texture,
                                const render::RenderSettings& settings, int views);

// Samples `generator` (inference mode) with options.samples codes drawn from options.seed and
// options.truncation (prior::sample_latent). Classes cycle over [0, class_count) for a
// conditional model.
Image sample_grid(prior::Generator& generator, const Mesh& template_mesh,
                  const SampleGridOptions& options);

// Folds `generator`'s spectral norms first: the grid of the model file it exports.
Image sample_grid(TrainableGenerator& generator, const Mesh& template_mesh,
                  const SampleGridOptions& options);

}  // namespace meshinv::train
