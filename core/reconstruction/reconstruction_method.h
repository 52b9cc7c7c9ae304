#pragma once
// The method that turns a pre-processed photo into an InversionResult, built once for a batch of
// photos: the GAN inversion with a generator model file (core/inversion/inverter.h), or the
// no-prior baseline that fits the mesh and texture maps directly (core/inversion/direct_fit.h).
// `meshinv reconstruct`, `meshinv evaluate` and the MeshLab facade all run through it.
#include <cstdint>
#include <optional>
#include <string>

#include "core/inversion/direct_fit.h"
#include "core/inversion/inverter.h"
#include "core/reconstruction/job_mask.h"
#include "core/reconstruction/reconstruction_report.h"

namespace meshinv::reconstruction {

class ReconstructionMethod {
 public:
  // With `model_path`, the GAN inversion: loads the generator and hashes the file (model()).
  // Without, the no-prior baseline with `direct`. Throws meshinv::Error naming the model file
  // for a bad one, or for invalid options.
  ReconstructionMethod(const std::optional<std::string>& model_path,
                       const inversion::InversionOptions& options,
                       const inversion::DirectFitOptions& direct = {});
  ReconstructionMethod(const ReconstructionMethod&) = delete;
  ReconstructionMethod& operator=(const ReconstructionMethod&) = delete;

  inversion::InversionMethod kind() const;
  const inversion::InversionOptions& options() const;
  const Mesh& template_mesh() const;
  // The model file as the report names it; empty for the no-prior baseline.
  const ModelIdentity& model() const { return model_; }
  // The generator's products (options().precision resolved when the model was loaded); fp32 for
  // the baseline, which has no generator.
  nn::Precision precision() const;
  // The baseline's own options, for the reconstruction's report; null for the GAN inversion.
  const inversion::DirectFitOptions* direct_options() const;

  // The class to run with (core/prior/class_rule.h; `source` names where `requested` came from,
  // for the error). The baseline has no classes: none, whatever was requested (a batch list or a
  // dataset may have a class column for the GAN inversion; reconstruct refuses --class itself).
  std::optional<std::int64_t> resolve_class(std::optional<std::int64_t> requested,
                                            const std::string& source) const;
  // `class_index`: as resolve_class() returns it. `camera`: of the pre-processed crop; estimated
  // from the mask when absent.
  inversion::InversionResult run(const inversion::PreparedPhoto& photo,
                                 std::optional<std::int64_t> class_index,
                                 const std::optional<WeakPerspectiveCamera<float>>& camera,
                                 const inversion::ProgressCallback& progress = {});

  // The segmenter for photos without a mask (job_mask.h), kept here so that a batch loads it once.
  JobSegmenter& segmenter() { return segmenter_; }

 private:
  ModelIdentity model_;
  std::optional<inversion::Inverter> inverter_;    // set for the GAN inversion
  std::optional<inversion::DirectFitter> direct_;  // set for the no-prior baseline
  JobSegmenter segmenter_;
};

}  // namespace meshinv::reconstruction
