#include "core/reconstruction/reconstruction_method.h"

#include "core/prior/class_rule.h"
#include "core/prior/generator_file.h"
#include "core/reconstruction/file_hash.h"

namespace meshinv::reconstruction {

ReconstructionMethod::ReconstructionMethod(const std::optional<std::string>& model_path,
                                           const inversion::InversionOptions& options,
                                           const inversion::DirectFitOptions& direct) {
  if (!model_path) {
    direct_.emplace(options, direct);
    return;
  }
  model_.path = *model_path;
  model_.hash = file_hash(model_.path);
  std::unique_ptr<prior::Generator> generator = prior::load_generator(model_.path);
  model_.config = generator->config();
  inverter_.emplace(std::move(generator), options);
}

inversion::InversionMethod ReconstructionMethod::kind() const {
  return inverter_ ? inversion::InversionMethod::gan_inversion
                   : inversion::InversionMethod::no_prior;
}

const inversion::InversionOptions& ReconstructionMethod::options() const {
  return inverter_ ? inverter_->options() : direct_->options();
}

const Mesh& ReconstructionMethod::template_mesh() const {
  return inverter_ ? inverter_->template_mesh() : direct_->template_mesh();
}

nn::Precision ReconstructionMethod::precision() const {
  return inverter_ ? inverter_->generator().precision() : nn::Precision::fp32;
}

const inversion::DirectFitOptions* ReconstructionMethod::direct_options() const {
  return direct_ ? &direct_->direct_options() : nullptr;
}

std::optional<std::int64_t> ReconstructionMethod::resolve_class(
    std::optional<std::int64_t> requested, const std::string& source) const {
  if (inverter_) return prior::resolve_class(model_.config.class_count, requested, source);
  return std::nullopt;  // the baseline has no model, so nothing a class could select
}

inversion::InversionResult ReconstructionMethod::run(
    const inversion::PreparedPhoto& photo, std::optional<std::int64_t> class_index,
    const std::optional<WeakPerspectiveCamera<float>>& camera,
    const inversion::ProgressCallback& progress) {
  if (inverter_) return inverter_->invert(photo, class_index, camera, progress);
  return direct_->fit(photo, camera, progress);
}

}  // namespace meshinv::reconstruction
