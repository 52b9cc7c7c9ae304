#include "core/evaluation/evaluation_header.h"

#include "core/reconstruction/reconstruction_report.h"

namespace meshinv::evaluation {

namespace {

using Json = nlohmann::ordered_json;

// Which mask and texture terms the run optimised (the ablations of docs/results.md), as
// weights, 0 when off; each item's report.json has the full term list.
Json loss_weights(const loss::LossOptions& l) {
  const auto weight_of = [](const loss::LossTerm& term) {
    return term.enabled ? term.weight : 0.0;
  };
  return {{"chamfer_mask", weight_of(l.chamfer_mask)},
          {"iou_mask", weight_of(l.iou_mask)},
          {"l1_mask", weight_of(l.l1_mask)},
          {"chamfer_texture_pixel", weight_of(l.chamfer_texture_pixel)},
          {"chamfer_texture_pixel_reverse", weight_of(l.chamfer_texture_pixel_reverse)},
          {"l1_texture", weight_of(l.l1_texture)}};
}

Json options_json(const reconstruction::ReconstructionMethod& method, const RunSelection& selection,
                  const ItemSettings& settings) {
  const inversion::InversionOptions& options = method.options();
  Json json = {{"split", dataset::split_name(selection.split)},
               {"limit", selection.limit},
               {"camera", selection.camera},
               {"mask", selection.mask},
               {"seed", options.seed},
               {"precision", nn::precision_name(method.precision())},
               {"precision_requested", nn::precision_request_name(options.precision)}};
  if (method.kind() == inversion::InversionMethod::gan_inversion) {
    json["init_samples"] = options.init_samples;
    json["init_finalists"] = options.init_finalists;
  }
  json["iterations"] = options.iterations;
  json["early_stop"] = reconstruction::early_stop_json(options.early_stop);
  json["smoothness_weight"] =
      options.losses.smoothness.enabled ? options.losses.smoothness.weight : 0.0;
  json["loss_weights"] = loss_weights(options.losses);
  const bool feature =
      options.losses.chamfer_texture_feature.enabled && !options.vgg_weights.empty();
  json["loss_weights"]["chamfer_texture_feature"] =
      feature ? options.losses.chamfer_texture_feature.weight : 0.0;
  json["vgg"] = feature ? Json(options.vgg_weights) : Json();
  json["spatial_threshold"] = options.losses.chamfer_texture.spatial_threshold;
  json["camera_fine_tuning"] = inversion::camera_fine_tuning_name(options.camera_fine_tuning);
  json["surface_samples"] = settings.metrics.surface.samples;
  json["thresholds"] = settings.metrics.surface.thresholds;
  json["voxels"] = settings.metrics.voxel_resolution;
  return json;
}

}  // namespace

Json evaluation_header(const reconstruction::ReconstructionMethod& method,
                       const RunSelection& selection, const ItemSettings& settings, const Json& fid,
                       const RunCounts& counts) {
  const inversion::DirectFitOptions* direct = method.direct_options();
  Json header;
  header["method"] = inversion::inversion_method_name(method.kind());
  header["manifest"] = selection.manifest;
  header["model"] =
      direct ? Json() : Json{{"path", method.model().path}, {"hash", method.model().hash}};
  header["fid"] = fid;
  header["options"] = options_json(method, selection, settings);
  if (direct) {
    header["no_prior"] = {{"texture_resolution", direct->texture_resolution},
                          {"template_rings", direct->template_rings},
                          {"texture_start", inversion::texture_start_name(direct->texture_start)},
                          {"shape_learning_rates", direct->shape_learning_rates},
                          {"texture_learning_rates", direct->texture_learning_rates}};
  }
  header["rows"] = counts.rows;
  header["pending"] = counts.pending;
  header["this_run"] = {{"shard", selection.shard.name()},
                        {"evaluated", counts.evaluated},
                        {"failed", counts.failed},
                        {"seconds", counts.seconds}};
  return header;
}

}  // namespace meshinv::evaluation
