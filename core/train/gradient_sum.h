#pragma once
// Data-parallel training (issue 21): each rank's parameter gradients are its share's part of the
// whole batch's loss (the losses divide by the whole batch's counts, gan_losses.h), so their sum
// over the ranks is the whole batch's gradient, which every rank then applies in the same Adam
// step.
#include <vector>

#include "core/nn/tensor.h"
#include "core/scaleout/communicator.h"

namespace meshinv::train {

// Sums every parameter's gradient over the ranks in one reduction of a flat copy (`buffer`, kept
// by the caller between steps). Nothing to do for a single process.
void sum_gradients_over_ranks(const std::vector<nn::Parameter*>& parameters,
                              scaleout::Communicator& communicator, std::vector<float>& buffer);

}  // namespace meshinv::train
