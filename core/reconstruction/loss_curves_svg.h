#pragma once
// The loss curves of an inversion as a hand-written SVG: the weighted total and each weighted term
// per iteration on a log scale, stages separated by dashed lines.
#include <string>
#include <vector>

#include "core/inversion/inverter.h"
#include "core/loss/loss_options.h"

namespace meshinv::reconstruction {

std::string loss_curves_svg(const std::vector<inversion::StageLog>& stages,
                            const loss::LossOptions& weights);

}  // namespace meshinv::reconstruction
