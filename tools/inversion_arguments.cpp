#include "tools/inversion_arguments.h"

#include <initializer_list>
#include <string>
#include <utility>

#include "core/nn/precision.h"
#include "core/reconstruction/default_model.h"
#include "core/reconstruction/reconstruction_files.h"
#include "geometry/error.h"

namespace meshinv::cli {
namespace {

double weight_option(const Arguments& args, const std::string& name, double fallback) {
  const double weight = args.get_number(name).value_or(fallback);
  if (weight < 0) throw Error("option --" + name + " must be ≥ 0, got " + *args.get(name));
  return weight;
}

// The no-prior baseline's options (--rings, --texture-size, --texture-start, --shape-rate and
// --texture-rate: the first stage's rate, the others scaled alike) for `stages` stages.
inversion::DirectFitOptions read_direct_fit_options(const Arguments& args, size_t stages) {
  inversion::DirectFitOptions direct;
  direct.template_rings = args.get_int("rings", inversion::kDirectTemplateRings);
  direct.texture_resolution = args.get_int("texture-size", inversion::kDirectTextureResolution);
  direct.texture_start =
      args.get_parsed("texture-start", inversion::parse_texture_start, direct.texture_start);
  const auto scale_rates = [&](const char* option, std::vector<float>& rates) {
    if (!args.has(option)) return;
    const double first = *args.get_number(option);
    if (!(first > 0)) throw Error(std::string("option --") + option + " must be > 0");
    const float factor = float(first / rates[0]);
    for (float& rate : rates) rate *= factor;
  };
  scale_rates("shape-rate", direct.shape_learning_rates);
  scale_rates("texture-rate", direct.texture_learning_rates);
  inversion::validate(direct, stages);
  return direct;
}

// --early-stop or --no-early-stop (else the method's default: on for the GAN inversion, off for
// the no-prior baseline) and the rule's settings, which need it on.
inversion::EarlyStopOptions read_early_stop(const Arguments& args,
                                            inversion::EarlyStopOptions rule) {
  if (args.has("early-stop") && args.has("no-early-stop")) {
    throw Error("options --early-stop and --no-early-stop exclude each other");
  }
  if (args.has("early-stop")) rule.enabled = true;
  if (args.has("no-early-stop")) rule.enabled = false;
  for (const char* setting : {"early-stop-tolerance", "early-stop-window"}) {
    if (args.has(setting) && !rule.enabled) {
      throw Error(std::string("option --") + setting + " needs the early stop on (" +
                  (args.has("no-early-stop") ? "--no-early-stop was given" : "give --early-stop") +
                  ")");
    }
  }
  rule.tolerance = args.get_number("early-stop-tolerance", rule.tolerance, 0.0, 1.0);
  rule.window = args.get_int("early-stop-window", rule.window, 1, inversion::kMaxStageIterations);
  return rule;
}

void refuse_other_method_options(const Arguments& args, bool no_prior) {
  const auto refuse = [&args](std::initializer_list<const char*> options, const char* why) {
    for (const char* option : options) {
      if (args.has(option)) throw Error(std::string("--") + option + why);
    }
  };
  if (no_prior) {
    refuse({"model", "init-samples", "init-finalists", "raw-quaternion", "refine", "precision"},
           " does not apply to --no-prior (there is no model)");
    refuse({"mask-loss", "texture-loss", "silhouette-weight", "fixed-camera", "fine-tune-camera"},
           " is an ablation of the GAN inversion, not of --no-prior");
  } else {
    refuse({"rings", "texture-start", "shape-rate", "texture-rate"}, " goes with --no-prior");
  }
}

}  // namespace

const std::vector<OptionSpec>& inversion_option_specs() {
  static const std::vector<OptionSpec> specs = {
      {"model", true, "generator model (.safetensors; default: $MESHINV_MODEL, else the bundled)"},
      {"no-prior", false, "the no-prior baseline: fit mesh map and texture directly (no model)"},
      {"rings", true, "with --no-prior: template rings, 31 (cars, default) or 16 (CUB)"},
      {"shape-rate", true, "with --no-prior: stage-1 Adam rate of the mesh map (default 0.01)"},
      {"texture-rate", true, "with --no-prior: stage-1 Adam rate of the texture (default 0.1)"},
      {"texture-start", true, "with --no-prior: start texture, photo-mean (default) or grey"},
      {"texture-size", true, "mesh.png side (photo 512, else the model's; --no-prior 128)"},
      {"texture", true, "mesh.png from the photo (default) or generated (the method's texture)"},
      {"seed", true, "seed of the z candidates and the Chamfer subsampling (default 1234)"},
      {"init-samples", true, "random z candidates scored for the start (default 500)"},
      {"init-finalists", true, "candidates the full objective scores after screening (10; 0: all)"},
      {"iterations", true, "iterations per stage, 1 to 4 stages (default 50,50,50,50)"},
      {"refine", true, "shape refinement iterations after the stages (default 100; 0: off)"},
      {"early-stop", false, "end a stage once its loss stops moving (default; --no-prior: off)"},
      {"no-early-stop", false, "run every stage's iterations, the reference's schedule"},
      {"early-stop-tolerance", true,
       "stop a stage when a window's best-loss gain < T × the gain so far (0.01)"},
      {"early-stop-window", true, "that window in iterations; a stage runs ≥ 2 (default 5)"},
      {"mask-loss", true, "chamfer (default, the reference's), iou or l1 (Table 4 ablation)"},
      {"mask-weight", true, "weight of the mask loss (default 10)"},
      {"texture-loss", true, "chamfer (default, pixel-level) or l1 inside the mask (Table 4)"},
      {"texture-weight", true, "weight of the texture loss (default 1)"},
      {"silhouette-weight", true, "weight of an added soft-IoU silhouette term (default 0: off)"},
      {"spatial-threshold", true, "NDC distance the texture Chamfer ignores (0.16; Table 6)"},
      {"reverse-texture-weight", true, "weight of the photo → render texture Chamfer (0: off)"},
      {"vgg", true, "VGG-19 weights (tools/convert_vgg.py): the reference's feature texture term"},
      {"fixed-camera", false, "keep the start camera, even one estimated from the mask"},
      {"fine-tune-camera", false, "fine-tune a given camera too, as the reference does"},
      {"smoothness", false, "add the smoothness term (weight 5e-5; off in the reference)"},
      {"smoothness-weight", true, "smoothness weight (5e-5 with --smoothness; --no-prior 1e-3)"},
      {"raw-quaternion", false, "reference quirk: optimise the quaternion unnormalised"},
      {"threads", true, "threads for rendering and losses (default: all)"},
      {"precision", true, "generator products: fp32, bf16 (AVX512_BF16 CPUs) or auto (default)"},
  };
  return specs;
}

std::vector<OptionSpec> with_inversion_options(std::vector<OptionSpec> command_options) {
  const std::vector<OptionSpec>& inversion = inversion_option_specs();
  command_options.insert(command_options.end() - 1, inversion.begin(), inversion.end());
  return command_options;
}

MethodArguments read_method_arguments(const Arguments& args) {
  MethodArguments method;
  method.no_prior = args.has("no-prior");
  refuse_other_method_options(args, method.no_prior);
  method.options =
      read_inversion_options(args, method.no_prior ? inversion::direct_fit_inversion_options()
                                                   : inversion::InversionOptions());
  if (method.no_prior) {
    method.direct = read_direct_fit_options(args, method.options.iterations.size());
  } else {
    method.model_path = args.get("model").value_or(reconstruction::default_model_path());
    method.texture_size = args.get_int("texture-size", 0, 0, reconstruction::kMaxTextureSize);
  }
  method.texture = args.get_parsed("texture", reconstruction::parse_texture_source,
                                   reconstruction::TextureSource::photo);
  try {
    reconstruction::validate(method.output_options());
  } catch (const Error& error) {
    throw Error(std::string("option --texture-size: ") + error.what());
  }
  return method;
}

inversion::InversionOptions read_inversion_options(const Arguments& args,
                                                   inversion::InversionOptions defaults) {
  inversion::InversionOptions options = std::move(defaults);
  options.seed = args.get_seed("seed", options.seed);
  options.init_samples =
      args.get_int("init-samples", options.init_samples, 0, inversion::kMaxInitSamples);
  options.init_finalists =
      args.get_int("init-finalists", options.init_finalists, 0, inversion::kMaxInitSamples);
  options.iterations =
      args.get_parsed("iterations", inversion::parse_stage_iterations, options.iterations);
  options.refinement.iterations =
      args.get_int("refine", options.refinement.iterations, 0, inversion::kMaxStageIterations);
  options.early_stop = read_early_stop(args, options.early_stop);

  loss::LossOptions& losses = options.losses;
  const loss::MaskLoss mask_loss =
      args.get_parsed("mask-loss", loss::parse_mask_loss, loss::MaskLoss::chamfer);
  loss::select_mask_loss(losses, mask_loss,
                         weight_option(args, "mask-weight", loss::kChamferMaskWeight));
  const loss::TextureLoss texture_loss =
      args.get_parsed("texture-loss", loss::parse_texture_loss, loss::TextureLoss::chamfer);
  loss::select_texture_loss(
      losses, texture_loss,
      weight_option(args, "texture-weight", loss::kChamferTexturePixelWeight));
  const double silhouette = weight_option(args, "silhouette-weight", 0);
  if (silhouette > 0) {
    if (mask_loss == loss::MaskLoss::iou) {
      throw Error(
          "option --silhouette-weight: the soft IoU is already the mask loss (--mask-loss iou)");
    }
    losses.iou_mask = {true, silhouette};
  }
  if (args.has("spatial-threshold")) {
    if (texture_loss != loss::TextureLoss::chamfer) {
      throw Error("option --spatial-threshold applies to the Chamfer texture loss only");
    }
    losses.chamfer_texture.spatial_threshold =
        weight_option(args, "spatial-threshold", losses.chamfer_texture.spatial_threshold);
  }
  if (args.has("vgg")) inversion::use_vgg_weights(options, *args.get("vgg"));
  if (args.has("reverse-texture-weight")) {
    inversion::set_reverse_texture_weight(options,
                                          weight_option(args, "reverse-texture-weight", 0));
  }
  options.camera_fine_tuning =
      inversion::camera_fine_tuning_of(args.has("fixed-camera"), args.has("fine-tune-camera"));
  if (args.has("smoothness")) losses.smoothness.enabled = true;
  if (args.has("smoothness-weight")) {
    const double weight = weight_option(args, "smoothness-weight", 0);
    losses.smoothness.enabled = weight > 0;
    losses.smoothness.weight = weight;
  }
  if (args.has("raw-quaternion")) options.quaternion_mode = QuaternionMode::raw;
  options.threads = args.get_int("threads", 0, 0, inversion::kMaxThreads);
  options.precision = args.get_parsed("precision", nn::parse_precision_request, options.precision);
  inversion::validate(options);
  return options;
}

}  // namespace meshinv::cli
