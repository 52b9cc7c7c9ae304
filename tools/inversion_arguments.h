#pragma once
// The command-line options of the inversion (method-reference §5, §6, and the ablations of the
// paper's Table 4 / Table 6), shared by every subcommand that inverts photos (reconstruct,
// evaluate): the option table and its reading into InversionOptions.
#include <vector>

#include "core/inversion/direct_fit.h"
#include "core/inversion/inversion_options.h"
#include "tools/arguments.h"

namespace meshinv::cli {

// --seed, --init-samples, --init-finalists, --iterations, --mask-loss, --mask-weight,
// --texture-loss, --texture-weight, --silhouette-weight, --spatial-threshold, --fixed-camera,
// --smoothness, --smoothness-weight, --raw-quaternion, --threads.
const std::vector<OptionSpec>& inversion_option_specs();

// `command_options` (ending with --help) with the inversion's options inserted before --help.
std::vector<OptionSpec> with_inversion_options(std::vector<OptionSpec> command_options);

// Throws meshinv::Error when `no_prior` and an ablation switch of the GAN inversion is given:
// the no-prior baseline's objective has the Chamfer mask and texture terms only, and refines its
// camera.
void refuse_ablations_with_no_prior(const Arguments& args, bool no_prior);

// The options given in `args` over `defaults` (the reference's unless a method has its own, e.g.
// the no-prior baseline's direct_fit_inversion_options()). Throws meshinv::Error naming the
// option for a value out of range or a combination that does not apply (a silhouette term on
// top of the IoU mask loss, a spatial threshold without the Chamfer texture loss).
inversion::InversionOptions read_inversion_options(
    const Arguments& args, inversion::InversionOptions defaults = inversion::InversionOptions());

// The no-prior baseline's options given in `args` (--rings, --texture-size, --texture-start,
// --shape-rate, --texture-rate: the first stage's rate, the others scaled alike) for `stages`
// stages. Throws meshinv::Error naming the option for an invalid value.
inversion::DirectFitOptions read_direct_fit_options(const Arguments& args, size_t stages);

}  // namespace meshinv::cli
