#pragma once
// The command-line options of the reconstruction method, shared by every subcommand that inverts
// photos (reconstruct, evaluate): the model or the no-prior baseline with its own options, the
// inversion's objective and schedule (method-reference §5, §6, and the ablations of the paper's
// Table 4 / Table 6); the option table and its reading into the method's options.
#include <optional>
#include <string>
#include <vector>

#include "core/inversion/direct_fit.h"
#include "core/inversion/inversion_options.h"
#include "core/reconstruction/reconstruction_files.h"
#include "tools/arguments.h"

namespace meshinv::cli {

// The options of the method, its objective and schedule (each with its help).
const std::vector<OptionSpec>& inversion_option_specs();

// `command_options` (ending with --help) with the inversion's options inserted before --help.
std::vector<OptionSpec> with_inversion_options(std::vector<OptionSpec> command_options);

// The method the options choose, as reconstruction::ReconstructionMethod takes it.
struct MethodArguments {
  bool no_prior = false;
  std::optional<std::string> model_path;  // the GAN inversion's model (default: the bundled)
  inversion::InversionOptions options;
  inversion::DirectFitOptions direct;  // the no-prior baseline's
  int texture_size = 0;                // of the written texture (GAN inversion; 0: the default)
  reconstruction::TextureSource texture = reconstruction::TextureSource::photo;

  // The texture size and source as the job takes them (the mesh options left at their defaults).
  reconstruction::ReconstructionOutputOptions output_options() const {
    reconstruction::ReconstructionOutputOptions output;
    output.texture_size = texture_size;
    output.texture = texture;
    return output;
  }

  inversion::InversionMethod kind() const {
    return no_prior ? inversion::InversionMethod::no_prior
                    : inversion::InversionMethod::gan_inversion;
  }
};

// Throws meshinv::Error naming the option for an invalid value, or for an option of the other
// method: the model's (--model, --init-samples, --init-finalists, --raw-quaternion, --refine,
// --precision) and the GAN inversion's ablation switches with --no-prior (its objective has the
// Chamfer mask and texture terms only, and refines its camera), the baseline's without it.
MethodArguments read_method_arguments(const Arguments& args);

// The inversion's options given in `args` over `defaults` (the reference's unless a method has its
// own, e.g. the no-prior baseline's direct_fit_inversion_options()). Throws meshinv::Error naming
// the option for a value out of range or a combination that does not apply (a silhouette term on
// top of the IoU mask loss, a spatial threshold without the Chamfer texture loss).
inversion::InversionOptions read_inversion_options(
    const Arguments& args, inversion::InversionOptions defaults = inversion::InversionOptions());

}  // namespace meshinv::cli
