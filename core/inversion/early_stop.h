#pragma once
// Early stop of an optimisation stage (ours, issue 23; docs/reconstruction.md, "Early stop"): a
// stage ends once its loss has stopped moving, instead of running all its iterations. On by
// default in the GAN inversion (InversionOptions), off in the no-prior baseline, whose stages
// it was not measured on. The rule compares the stage's best loss over its last `window`
// iterations with its best before them, against the progress the whole optimisation has made
// since its first iteration, so that neither the loss's scale nor a constant part of it (the
// pixel Chamfer term's ≈ 1 floor on real photos) changes when it stops.
#include <vector>

#include "core/inversion/loss_terms.h"

namespace meshinv::inversion {

// Measured on the 12 val pictures with the bundled prior (docs/performance.md, "Fewer products"):
// windows of 5 and 10 moved every figure by far less than the item-to-item spread, alike; 5
// saves the more.
inline constexpr double kEarlyStopTolerance = 0.01;
inline constexpr int kEarlyStopWindow = 5;

struct EarlyStopOptions {
  bool enabled = false;  // the struct's default; InversionOptions turns it on
  // Of the progress since the first iteration; 0: stop once a window brings no new best.
  double tolerance = kEarlyStopTolerance;
  int window = kEarlyStopWindow;  // iterations; a stage runs at least two windows
};

// Whether a stage whose iterations so far recorded `losses` (before each update) has stopped
// moving: with n = losses.size() ≥ 2·window, the best total of the last `window` iterations
// improves on the best of the stage's earlier ones by less than `tolerance` × (start − the best
// of both), where `start` is the total at the optimisation's first iteration (its first stage's
// first loss). False when the rule is off or fewer iterations ran.
bool stage_has_settled(const std::vector<LossTerms>& losses, double start,
                       const EarlyStopOptions& rule);

}  // namespace meshinv::inversion
