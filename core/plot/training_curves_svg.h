#pragma once
// GAN training's loss curves (loss_curves.svg of a training run): the discriminators' real and
// fake terms and the generator's terms, each as means over windows of steps of its kind, on a
// linear scale. Over plain (iteration, value) series, so that it needs nothing of core/train.
#include <string>
#include <utility>
#include <vector>

namespace meshinv::plot {

using IterationValues = std::vector<std::pair<double, double>>;  // (iteration, value) per step

struct TrainingLosses {
  // One entry per discriminator step.
  IterationValues uv_real, uv_fake, patch_real, patch_fake;
  // One entry per generator step.
  IterationValues generator_uv, generator_patch;
};

// Steps of one kind per plotted point.
constexpr int kTrainingCurveWindow = 25;

// Each series as the means of consecutive runs of `window` steps, placed at the run's last
// iteration; an incomplete last run is not drawn.
std::string training_curves_svg(const TrainingLosses& losses, int window = kTrainingCurveWindow);

}  // namespace meshinv::plot
