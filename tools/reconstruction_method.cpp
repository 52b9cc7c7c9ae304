#include "tools/reconstruction_method.h"

namespace meshinv::cli {

inversion::InversionMethod ReconstructionMethod::kind() const {
  return inverter ? inversion::InversionMethod::gan_inversion
                  : inversion::InversionMethod::no_prior;
}

const inversion::InversionOptions& ReconstructionMethod::options() const {
  return inverter ? inverter->options() : direct->options();
}

const Mesh& ReconstructionMethod::template_mesh() const {
  return inverter ? inverter->template_mesh() : direct->template_mesh();
}

const inversion::DirectFitOptions* ReconstructionMethod::direct_options() const {
  return direct ? &direct->direct_options() : nullptr;
}

inversion::InversionResult ReconstructionMethod::run(
    const PhotoAndMask& input, std::optional<std::int64_t> class_index,
    const std::optional<WeakPerspectiveCamera<float>>& camera,
    const inversion::ProgressCallback& progress) {
  if (inverter) return inverter->invert(input.photo, input.mask, class_index, camera, progress);
  return direct->fit(input.photo, input.mask, camera, progress);
}

}  // namespace meshinv::cli
