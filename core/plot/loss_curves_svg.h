#pragma once
// The inversion's loss curves (loss_curves.svg of a reconstruction): the total and each enabled
// weighted term per iteration on a log scale, the stages separated by dashed lines.
#include <string>
#include <vector>

#include "core/inversion/inverter.h"
#include "core/loss/loss_options.h"

namespace meshinv::plot {

std::string loss_curves_svg(const std::vector<inversion::StageLog>& stages,
                            const loss::LossOptions& weights);

}  // namespace meshinv::plot
