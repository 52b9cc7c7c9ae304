#pragma once
// The staged optimisation both inversions run (method-reference §6): stage k sets every Adam's
// k-th learning rate, then each iteration evaluates the objective with its gradient, records the
// losses and steps the Adams. A non-finite objective or gradient restores the last state where
// both were finite and stops the stage with a warning. With the problem's early stop on, a stage
// also ends once its loss has stopped moving (early_stop.h). The GAN inversion (Inverter) optimises
// z and the pose, the no-prior baseline (DirectFitter) the two half maps and the pose; what differs
// (the variables, their Adams, how to evaluate) is a StagedProblem.
#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/inversion/early_stop.h"
#include "core/inversion/loss_terms.h"
#include "core/inversion/progress.h"
#include "core/nn/adam.h"

namespace meshinv::inversion {

// What one stage did.
struct StageLog {
  float latent_learning_rate = 0, pose_learning_rate = 0;
  std::vector<LossTerms> losses;        // one per iteration, before its update
  int planned_iterations = 0;           // what the schedule asked for; losses.size() ran
  bool stopped_early = false;           // the early-stop rule ended it (early_stop.h)
  std::string warning;                  // set when the stage stopped on a non-finite value
  double seconds = 0, cpu_seconds = 0;  // wall clock; process CPU, all threads
};

// One Adam of a staged optimisation and its learning rate in each stage.
struct ScheduledAdam {
  nn::Adam* adam = nullptr;
  std::vector<float> learning_rates;     // at least one per stage
  float StageLog::*logged_as = nullptr;  // the StageLog field recording the rate; null: none
  bool steps = true;  // false: its variables keep their values (a camera that is not fine-tuned)
};

// The objective at the variables' values.
struct Evaluation {
  LossTerms terms;
  bool finite = false;  // false: the vertices, the loss or (when asked for) the gradient is not
};

struct StagedProblem {
  // Every variable an Adam updates: what the last finite state keeps and a restore puts back.
  std::vector<nn::Parameter*> variables;
  std::vector<ScheduledAdam> adams;  // stepped in this order
  // The objective at the variables' values; with `gradient` and a finite result, also dL/dv in
  // the gradient of each variable v.
  std::function<Evaluation(bool gradient)> evaluate;
  // The progress phase of every stage; empty: "stage k", k from 1.
  std::string phase;
  EarlyStopOptions early_stop;  // off by default: every stage runs all its iterations
};

class StagedOptimisation {
 public:
  // The variables' values now are the first last finite state: the caller has evaluated the
  // objective there and found it finite.
  explicit StagedOptimisation(StagedProblem problem);
  // Runs one stage per entry of `iterations` (that many iterations, fewer when the early stop
  // ends it; Adam steps after each finite evaluation, then progress "stage k", k from 1) and
  // returns their records. A stage that stops on a non-finite value adds its warning to
  // `warnings` too.
  std::vector<StageLog> run(const std::vector<int>& iterations, const ProgressCallback& progress,
                            std::vector<std::string>& warnings);
  // The losses of the final state: where the stages left the variables or, when the objective is
  // not finite there, the last finite state (restored, with a warning into `warnings`). The
  // objective's last evaluation is at that state.
  LossTerms final_losses(std::vector<std::string>& warnings);

 private:
  StageLog run_stage(size_t stage, int iterations, const ProgressCallback& progress);
  void keep_finite_state();
  void restore_finite_state();

  StagedProblem problem_;
  std::vector<Eigen::VectorXf> last_finite_;  // one per variable
  // The total at the first iteration of the first stage: the early stop's measure of progress.
  std::optional<double> start_loss_;
};

}  // namespace meshinv::inversion
