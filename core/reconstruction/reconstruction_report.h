#pragma once
// report.json of a reconstruction: every loss term per iteration and stage, mask IoU, the initial
// and final camera, z, the crop, timings, the options, the model's identity and the output mesh's
// checks (docs/reconstruction.md).
#include <nlohmann/json.hpp>
#include <string>

#include "core/inversion/direct_fit.h"
#include "core/inversion/inverter.h"
#include "core/prior/generator_config.h"
#include "core/reconstruction/photo_texture.h"
#include "core/reconstruction/self_intersection_record.h"
#include "geometry/postprocess/postprocess.h"

namespace meshinv::reconstruction {

// A model file as the report names it.
struct ModelIdentity {
  std::string path;
  std::string hash;  // file_hash() of the file
  prior::GeneratorConfig config;
};

// The early-stop rule as the reports record it (report.json's options and the evaluation
// header's): enabled, tolerance, window.
nlohmann::ordered_json early_stop_json(const inversion::EarlyStopOptions& rule);

// The report (keys in a fixed order). `no_prior`: the baseline's options, for a result of the
// no-prior baseline (whose report has no model). `texture`: the written texture's sources (the
// "texture" section; its warning also joins "warnings"). `self_intersections`: where the mesh's
// self-intersections went (a "self_intersections" entry). The caller adds the sections of the
// files it writes and writes it 2-space indented.
nlohmann::ordered_json reconstruction_report_json(
    const inversion::InversionResult& result, const inversion::InversionOptions& options,
    const std::string& photo, const ModelIdentity& model,
    const postprocess::PostprocessReport& mesh_checks,
    const postprocess::PostprocessOptions& mesh_options,
    const inversion::DirectFitOptions* no_prior = nullptr, const TextureSummary* texture = nullptr,
    const SelfIntersectionRecord* self_intersections = nullptr);

}  // namespace meshinv::reconstruction
