#include "core/reconstruction/reconstruction_report.h"

#include <nlohmann/json.hpp>
#include <vector>

namespace meshinv::reconstruction {
namespace {

using Json = nlohmann::ordered_json;

// `residual`: with the shape refinement's residual term (a refined result's records).
Json terms_json(const inversion::LossTerms& t, bool residual) {
  Json terms = {{"total", t.total},
                {"chamfer_mask", t.chamfer_mask},
                {"chamfer_texture_pixel", t.chamfer_texture_pixel},
                {"chamfer_texture_pixel_reverse", t.chamfer_texture_pixel_reverse},
                {"chamfer_texture_feature", t.chamfer_texture_feature},
                {"latent", t.latent},
                {"smoothness", t.smoothness},
                {"iou_mask", t.iou_mask},
                {"l1_mask", t.l1_mask},
                {"l1_texture", t.l1_texture}};
  if (residual) terms["residual"] = t.residual;
  return terms;
}

Json camera_json(const WeakPerspectiveCamera<float>& c) {
  return {{"scale", c.scale},
          {"translation", {c.tx, c.ty}},
          {"rotation", {c.quaternion[0], c.quaternion[1], c.quaternion[2], c.quaternion[3]}}};
}

Json term_option(const loss::LossTerm& term) {
  return {{"enabled", term.enabled}, {"weight", term.weight}};
}

// The feature term is on only with VGG weights; the report names the file, or says why it is off.
Json feature_option(const inversion::InversionOptions& options) {
  const loss::LossTerm& term = options.losses.chamfer_texture_feature;
  const bool on = term.enabled && !options.vgg_weights.empty();
  Json json = {{"enabled", on}, {"weight", term.weight}};
  json["vgg"] = on ? Json(options.vgg_weights) : Json();
  if (!on) json["note"] = term.enabled ? "no VGG-19 weights given (--vgg)" : "switched off";
  return json;
}

}  // namespace

Json early_stop_json(const inversion::EarlyStopOptions& rule) {
  return {{"enabled", rule.enabled}, {"tolerance", rule.tolerance}, {"window", rule.window}};
}

namespace {

// The options that shaped the result; `precision`: the generator's products as they ran,
// `precision_requested`: as asked (auto resolves per machine, core/nn/precision.h).
Json options_json(const inversion::InversionResult& r, const inversion::InversionOptions& options) {
  const loss::LossOptions& l = options.losses;
  return {{"image_size", options.image_size},
          {"init_samples", options.init_samples},
          {"init_finalists", r.init_finalists},
          {"iterations", options.iterations},
          {"early_stop", early_stop_json(options.early_stop)},
          {"seed", options.seed},
          {"quaternion", options.quaternion_mode == QuaternionMode::raw ? "raw" : "normalized"},
          {"precision", nn::precision_name(r.precision)},
          {"precision_requested", nn::precision_request_name(options.precision)},
          {"chamfer_mask", term_option(l.chamfer_mask)},
          {"chamfer_texture_pixel", term_option(l.chamfer_texture_pixel)},
          {"chamfer_texture_pixel_reverse", term_option(l.chamfer_texture_pixel_reverse)},
          {"chamfer_texture_feature", feature_option(options)},
          {"latent", term_option(l.latent)},
          {"smoothness", term_option(l.smoothness)},
          {"iou_mask", term_option(l.iou_mask)},
          {"l1_mask", term_option(l.l1_mask)},
          {"l1_texture", term_option(l.l1_texture)},
          {"chamfer_texture_spatial_threshold", l.chamfer_texture.spatial_threshold},
          {"chamfer_texture_spatial_offset", l.chamfer_texture.spatial_offset()},
          {"camera_fine_tuning", inversion::camera_fine_tuning_name(options.camera_fine_tuning)},
          {"refinement",
           {{"iterations", options.refinement.iterations},
            {"smoothness_weight", options.refinement.smoothness_weight},
            {"residual_weight", options.refinement.residual_weight},
            {"silhouette_weight", options.refinement.silhouette_weight},
            {"learning_rate", options.refinement.learning_rate},
            {"pose_learning_rate", options.refinement.pose_learning_rate}}}};
}

Json report_json(const inversion::InversionResult& r, const inversion::InversionOptions& options,
                 const std::string& photo, const std::string& model, const std::string& hash,
                 const prior::GeneratorConfig& config) {
  const bool refined = r.refinement.has_value();
  Json stages = Json::array();
  for (const inversion::StageLog& stage : r.stages) {
    Json iterations = Json::array();
    for (const inversion::LossTerms& t : stage.losses) iterations.push_back(terms_json(t, refined));
    stages.push_back(
        {{"latent_learning_rate", stage.latent_learning_rate},
         {"pose_learning_rate", stage.pose_learning_rate},
         {"iterations", iterations.size()},
         {"planned_iterations", stage.planned_iterations},
         {"stopped_early", stage.stopped_early},
         {"final", stage.losses.empty() ? Json() : terms_json(stage.losses.back(), refined)},
         {"losses", iterations},
         {"seconds", stage.seconds},
         {"warning", stage.warning}});
  }
  Json camera_estimate;
  if (r.camera_estimate) {
    camera_estimate = {{"hypotheses", r.camera_estimate->hypotheses},
                       {"search_mask_loss", r.camera_estimate->search_loss},
                       {"refined_mask_loss", r.camera_estimate->refined_loss}};
  }
  return {
      {"method", inversion::inversion_method_name(r.method)},
      {"photo", photo},
      {"model",
       {{"path", model},
        {"fnv1a64", hash},
        {"latent_dim", config.latent_dim},
        {"class_count", config.class_count},
        {"mesh_resolution", config.mesh_resolution},
        {"texture_resolution", config.texture_resolution}}},
      {"class", r.class_index},
      {"mask_iou", r.mask_iou},
      {"initial_camera", camera_json(r.initial_camera)},
      {"camera", camera_json(r.camera)},
      {"camera_source", r.camera_estimate ? "estimated from the mask" : "given"},
      {"camera_fine_tuned", r.camera_fine_tuned},
      {"camera_estimate", camera_estimate},
      {"z", std::vector<float>(r.z.data(), r.z.data() + r.z.size())},
      {"crop", {{"x0", r.input.crop.x0}, {"y0", r.input.crop.y0}, {"side", r.input.crop.side}}},
      {"initial_losses", terms_json(r.initial_losses, refined)},
      {"final_losses", terms_json(r.final_losses, refined)},
      {"stages", stages},
      {"timings_seconds",
       {{"prepare", r.timings.prepare},
        {"camera", r.timings.camera},
        {"initialisation", r.timings.initialisation},
        {"optimisation", r.timings.optimisation},
        {"refinement", r.timings.refinement},
        {"total", r.timings.total}}},
      {"cpu_seconds",
       {{"prepare", r.cpu_timings.prepare},
        {"camera", r.cpu_timings.camera},
        {"initialisation", r.cpu_timings.initialisation},
        {"optimisation", r.cpu_timings.optimisation},
        {"refinement", r.cpu_timings.refinement},
        {"total", r.cpu_timings.total}}},
      {"options", options_json(r, options)},
      {"warnings", r.warnings},
  };
}

// The written texture: what was asked for and written, its size and where its texels come from.
Json texture_json(const TextureSummary& t) {
  const ColourTransfer& c = t.colour_match;
  return {{"requested", texture_source_name(t.requested)},
          {"source", texture_source_name(t.written)},
          {"size", t.size},
          {"covered_texels", t.covered_texels},
          {"fractions", {{"seen", t.seen}, {"mirrored", t.mirrored}, {"generated", t.generated}}},
          {"colour_match",
           {{"gain", {c.gain[0], c.gain[1], c.gain[2]}},
            {"offset", {c.offset[0], c.offset[1], c.offset[2]}}}},
          {"warning", t.warning ? Json(*t.warning) : Json(nullptr)}};
}

}  // namespace

Json reconstruction_report_json(const inversion::InversionResult& result,
                                const inversion::InversionOptions& options,
                                const std::string& photo, const ModelIdentity& model,
                                const postprocess::PostprocessReport& mesh_checks,
                                const postprocess::PostprocessOptions& mesh_options,
                                const inversion::DirectFitOptions* no_prior,
                                const TextureSummary* texture,
                                const SelfIntersectionRecord* self_intersections) {
  Json json = report_json(result, options, photo, model.path, model.hash, model.config);
  if (result.refinement) {
    const inversion::RefinementRecord& refinement = *result.refinement;
    json["refinement"] = {{"iterations", refinement.iterations},
                          {"mask_iou_before", refinement.mask_iou_before},
                          {"mask_iou_after", result.mask_iou},
                          {"losses_before", terms_json(refinement.losses_before, true)}};
  }
  if (no_prior) {
    json["model"] = nullptr;
    json["z"] = nullptr;
    json["no_prior"] = {
        {"texture_resolution", no_prior->texture_resolution},
        {"template_rings", no_prior->template_rings},
        {"texture_start", inversion::texture_start_name(no_prior->texture_start)},
        {"shape_learning_rates", no_prior->shape_learning_rates},
        {"texture_learning_rates", no_prior->texture_learning_rates},
        {"map_adam_betas", {inversion::kDirectMapAdamBeta1, inversion::kDirectMapAdamBeta2}}};
  }
  json["mesh_checks"] =
      Json::parse(postprocess::postprocess_report_json(mesh_checks, mesh_options));
  if (texture) {
    json["texture"] = texture_json(*texture);
    if (texture->warning) json["warnings"].push_back(*texture->warning);
  }
  if (self_intersections) {
    json["self_intersections"] = {
        {"before_refinement", self_intersections->before_refinement
                                  ? Json(*self_intersections->before_refinement)
                                  : Json()},
        {"decoded", self_intersections->decoded},
        {"unfolded_mirror_pairs", self_intersections->unfolded_mirror_pairs},
        {"remaining", self_intersections->remaining},
        {"status", self_intersections->status()}};
  }
  return json;
}

}  // namespace meshinv::reconstruction
