#pragma once
// The method that turns one photo into an InversionResult, built once for a batch of photos:
// the GAN inversion (core/inversion/inverter.h) or the no-prior baseline that fits the mesh and
// texture maps directly (core/inversion/direct_fit.h). `meshinv evaluate` runs either through it.
#include <cstdint>
#include <optional>

#include "core/inversion/direct_fit.h"
#include "core/inversion/inverter.h"
#include "geometry/image_io.h"

namespace meshinv::cli {

struct ReconstructionMethod {
  std::optional<inversion::Inverter> inverter;    // set for the GAN inversion
  std::optional<inversion::DirectFitter> direct;  // set for the no-prior baseline

  inversion::InversionMethod kind() const;
  const inversion::InversionOptions& options() const;
  const Mesh& template_mesh() const;
  // The baseline's own options, for the reconstruction's report; null for the GAN inversion.
  const inversion::DirectFitOptions* direct_options() const;
  // `class_index` only applies to the inversion (the baseline has no classes). `camera`: of the
  // pre-processed crop; estimated from the mask when absent.
  inversion::InversionResult run(const PhotoAndMask& input, std::optional<std::int64_t> class_index,
                                 const std::optional<WeakPerspectiveCamera<float>>& camera,
                                 const inversion::ProgressCallback& progress = {});
};

}  // namespace meshinv::cli
