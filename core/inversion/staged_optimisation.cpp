#include "core/inversion/staged_optimisation.h"

#include <utility>

#include "core/inversion/phase_profile.h"

namespace meshinv::inversion {

StagedOptimisation::StagedOptimisation(StagedProblem problem) : problem_(std::move(problem)) {
  keep_finite_state();
}

std::vector<StageLog> StagedOptimisation::run(const std::vector<int>& iterations,
                                              const ProgressCallback& progress,
                                              std::vector<std::string>& warnings) {
  std::vector<StageLog> logs;
  for (size_t stage = 0; stage < iterations.size(); ++stage) {
    logs.push_back(run_stage(stage, iterations[stage], progress));
    if (!logs.back().warning.empty()) warnings.push_back(logs.back().warning);
  }
  return logs;
}

StageLog StagedOptimisation::run_stage(size_t stage, int iterations,
                                       const ProgressCallback& progress) {
  const Stopwatch start;
  StageLog log;
  log.planned_iterations = iterations;
  for (ScheduledAdam& scheduled : problem_.adams) {
    scheduled.adam->options.learning_rate = scheduled.learning_rates[stage];
    if (scheduled.logged_as) log.*scheduled.logged_as = scheduled.learning_rates[stage];
  }
  const std::string name =
      problem_.phase.empty() ? "stage " + std::to_string(stage + 1) : problem_.phase;
  for (int i = 0; i < iterations; ++i) {
    const Evaluation value = problem_.evaluate(true);
    if (!value.finite) {
      restore_finite_state();
      log.warning = name + " stopped at iteration " + std::to_string(i + 1) +
                    ": the objective or its gradient is not finite; the last finite state was "
                    "restored";
      break;
    }
    keep_finite_state();
    log.losses.push_back(value.terms);
    for (ScheduledAdam& scheduled : problem_.adams) {
      if (scheduled.steps) scheduled.adam->step();
    }
    if (progress) progress({name, i + 1, iterations, value.terms.total});
    if (!start_loss_) start_loss_ = value.terms.total;
    if (stage_has_settled(log.losses, *start_loss_, problem_.early_stop)) {
      log.stopped_early = i + 1 < iterations;
      break;
    }
  }
  log.seconds = start.wall();
  log.cpu_seconds = start.cpu();
  return log;
}

LossTerms StagedOptimisation::final_losses(std::vector<std::string>& warnings) {
  if (!problem_.evaluate(false).finite) {
    restore_finite_state();
    warnings.push_back("the final state is not finite; the last finite state was restored");
  }
  return problem_.evaluate(false).terms;
}

void StagedOptimisation::keep_finite_state() {
  last_finite_.resize(problem_.variables.size());
  for (size_t v = 0; v < problem_.variables.size(); ++v) {
    last_finite_[v] = problem_.variables[v]->value.flat();
  }
}

void StagedOptimisation::restore_finite_state() {
  for (size_t v = 0; v < problem_.variables.size(); ++v) {
    problem_.variables[v]->value.flat() = last_finite_[v];
  }
}

}  // namespace meshinv::inversion
