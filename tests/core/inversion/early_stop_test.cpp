// The early-stop rule (core/inversion/early_stop.h) on the loss totals of a real inversion: the
// four stages of two val pictures (torcs-155-DTM_0005, assimp-jeep1_0005) inverted with the
// bundled prior by `meshinv evaluate` (report.json's stages, 6 decimals), and its use by the
// staged optimisation.
#include "core/inversion/early_stop.h"

#include <doctest/doctest.h>

#include <vector>

#include "core/inversion/direct_fit.h"
#include "core/inversion/inversion_options.h"
#include "core/inversion/staged_optimisation.h"

using namespace meshinv;
using namespace meshinv::inversion;

namespace {

// Stage 1 has a spike at iterations 15–18 (Adam with β1 = 0), after which the loss falls on.
const std::vector<std::vector<double>> kDtmStages = {
    {1.038491, 1.028299, 1.024868, 1.021576, 1.019828, 1.018457, 1.017047, 1.015747, 1.015078,
     1.015294, 1.013569, 1.012969, 1.012546, 1.012859, 1.023126, 1.020241, 1.050176, 1.042674,
     1.024310, 1.017113, 1.016350, 1.015902, 1.015539, 1.015201, 1.014972, 1.014714, 1.014566,
     1.014337, 1.014176, 1.013967, 1.013807, 1.013647, 1.013403, 1.013255, 1.013061, 1.012866,
     1.012739, 1.012611, 1.012400, 1.012323, 1.012096, 1.012011, 1.011920, 1.011840, 1.011690,
     1.011621, 1.011507, 1.011423, 1.011345, 1.011243},
    {1.011170, 1.011132, 1.011097, 1.011059, 1.011015, 1.010987, 1.010939, 1.010928, 1.010925,
     1.010908, 1.010864, 1.010831, 1.010751, 1.010767, 1.010712, 1.010694, 1.010705, 1.010641,
     1.010623, 1.010645, 1.010583, 1.010566, 1.010517, 1.010507, 1.010482, 1.010427, 1.010498,
     1.010436, 1.010448, 1.010400, 1.010397, 1.010384, 1.010403, 1.010393, 1.010361, 1.010356,
     1.010332, 1.010314, 1.010311, 1.010245, 1.010294, 1.010260, 1.010260, 1.010238, 1.010294,
     1.010220, 1.010249, 1.010217, 1.010202, 1.010246},
    {1.010185, 1.010192, 1.010185, 1.010219, 1.010166, 1.010198, 1.010217, 1.010173, 1.010164,
     1.010189, 1.010172, 1.010131, 1.010172, 1.010173, 1.010189, 1.010153, 1.010177, 1.010150,
     1.010210, 1.010139, 1.010128, 1.010133, 1.010165, 1.010134, 1.010161, 1.010209, 1.010149,
     1.010099, 1.010129, 1.010146, 1.010114, 1.010160, 1.010151, 1.010119, 1.010117, 1.010098,
     1.010125, 1.010157, 1.010130, 1.010161, 1.010117, 1.010134, 1.010150, 1.010128, 1.010142,
     1.010100, 1.010123, 1.010108, 1.010093, 1.010132},
    {1.010119, 1.010114, 1.010119, 1.010094, 1.010115, 1.010125, 1.010141, 1.010100, 1.010111,
     1.010102, 1.010116, 1.010102, 1.010085, 1.010135, 1.010116, 1.010086, 1.010103, 1.010123,
     1.010122, 1.010107, 1.010156, 1.010079, 1.010098, 1.010102, 1.010089, 1.010136, 1.010094,
     1.010121, 1.010103, 1.010080, 1.010085, 1.010084, 1.010094, 1.010070, 1.010100, 1.010099,
     1.010128, 1.010117, 1.010098, 1.010086, 1.010085, 1.010076, 1.010130, 1.010117, 1.010108,
     1.010082, 1.010099, 1.010102, 1.010083, 1.010091}};

// Stage 1 falls steadily all 50 iterations; stage 3 moves by noise only.
const std::vector<double> kJeepStage1 = {
    1.192699, 1.160319, 1.155134, 1.117779, 1.097952, 1.079730, 1.074429, 1.070171, 1.067715,
    1.066590, 1.065553, 1.064058, 1.063259, 1.062204, 1.060988, 1.060055, 1.059363, 1.059112,
    1.058592, 1.057657, 1.057007, 1.056370, 1.055404, 1.055175, 1.054894, 1.054320, 1.053804,
    1.053603, 1.053196, 1.052485, 1.051918, 1.051862, 1.050843, 1.050761, 1.050424, 1.050033,
    1.049448, 1.049523, 1.049039, 1.048467, 1.048026, 1.047634, 1.047325, 1.046937, 1.046510,
    1.046166, 1.045810, 1.045562, 1.045174, 1.044631};
const std::vector<double> kJeepStage3 = {
    1.041545, 1.041542, 1.041492, 1.041406, 1.041391, 1.041588, 1.041460, 1.041481, 1.041338,
    1.041494, 1.041442, 1.041601, 1.041478, 1.041492, 1.041370, 1.041535, 1.041652, 1.041367,
    1.041387, 1.041343, 1.041316, 1.041356, 1.041450, 1.041338, 1.041195, 1.041337, 1.041225,
    1.041390, 1.041342, 1.041234, 1.041576, 1.041236, 1.041341, 1.041204, 1.041555, 1.041536,
    1.041265, 1.041171, 1.041193, 1.041232, 1.041119, 1.041097, 1.041177, 1.041424, 1.041119,
    1.041126, 1.041193, 1.041188, 1.041157, 1.041082};

EarlyStopOptions rule(int window, double tolerance) {
  EarlyStopOptions r;
  r.enabled = true;
  r.window = window;
  r.tolerance = tolerance;
  return r;
}

// The iterations a stage with these totals runs under `stop`: the first count after which the
// rule says settled, else all of them; a·total + b throughout when given.
size_t iterations_run(const std::vector<double>& totals, double start, const EarlyStopOptions& stop,
                      double a = 1, double b = 0) {
  std::vector<LossTerms> losses;
  for (const double total : totals) {
    losses.push_back({});
    losses.back().total = a * total + b;
    if (stage_has_settled(losses, a * start + b, stop)) return losses.size();
  }
  return losses.size();
}

}  // namespace

TEST_CASE("early stop on a real inversion's stages: the default rule") {
  const double start = kDtmStages[0][0];
  const EarlyStopOptions stop = rule(kEarlyStopWindow, kEarlyStopTolerance);
  REQUIRE(stop.window == 5);
  // Stage 1 stops at 18, as the spike holds the best back for a window; stages 2 to 4 run the
  // minimum, two windows; the jeep's stage 1, still falling, runs 38 of its 50.
  CHECK(iterations_run(kDtmStages[0], start, stop) == 18);
  CHECK(iterations_run(kDtmStages[1], start, stop) == 10);
  CHECK(iterations_run(kDtmStages[2], start, stop) == 10);
  CHECK(iterations_run(kDtmStages[3], start, stop) == 10);
  CHECK(iterations_run(kJeepStage1, kJeepStage1[0], stop) == 38);
  CHECK(iterations_run(kJeepStage3, kJeepStage1[0], stop) == 10);
}

TEST_CASE("early stop: the window, the tolerance and the minimum of two windows") {
  const double start = kDtmStages[0][0];
  // A window of 10: stage 1 stops at 23, the spike holding the best back for 10 iterations;
  // stage 2 still falls at 1–3 % of the run's progress per window until 22; stages 3 and 4 run
  // the minimum, 2 windows; a loss still falling steadily runs its whole stage.
  const EarlyStopOptions ten = rule(10, 0.01);
  CHECK(iterations_run(kDtmStages[0], start, ten) == 23);
  CHECK(iterations_run(kDtmStages[1], start, ten) == 22);
  CHECK(iterations_run(kDtmStages[2], start, ten) == 20);
  CHECK(iterations_run(kDtmStages[3], start, ten) == 20);
  CHECK(iterations_run(kJeepStage1, kJeepStage1[0], ten) == 50);
  CHECK(iterations_run(kJeepStage3, kJeepStage1[0], ten) == 20);
  // A smaller tolerance waits longer; 0 stops only when a window brings no new best at all.
  CHECK(iterations_run(kDtmStages[1], start, rule(10, 0.003)) == 36);
  CHECK(iterations_run(kDtmStages[1], start, rule(10, 0)) == 50);
  CHECK(iterations_run(kDtmStages[2], start, rule(10, 0)) == 46);
  // Never before two windows, whatever the tolerance, and never when off.
  CHECK(iterations_run(kDtmStages[3], start, rule(10, 1.0)) == 20);
  EarlyStopOptions off = rule(10, 1.0);
  off.enabled = false;
  CHECK(iterations_run(kDtmStages[3], start, off) == 50);
}

TEST_CASE("early stop does not depend on the loss's scale or a constant part of it") {
  const double start = kDtmStages[0][0];
  for (const int window : {5, 10}) {
    for (const std::vector<double>& stage : kDtmStages) {
      const EarlyStopOptions stop = rule(window, kEarlyStopTolerance);
      CHECK(iterations_run(stage, start, stop, 8, -7) == iterations_run(stage, start, stop));
      CHECK(iterations_run(stage, start, stop, 0.25, 100) == iterations_run(stage, start, stop));
    }
  }
}

TEST_CASE("the staged optimisation ends a stage early by the rule and records it") {
  // Each iteration of stage 1 replays the next total of the DTM picture's stage 1, each of
  // stage 2 the next of its stage 3 (the values do not depend on the variables), so the stages
  // stop where the rule says.
  nn::Parameter x;
  x.resize({1, 1, 1, 1});
  nn::Adam adam({&x}, nn::AdamOptions{});
  std::vector<size_t> next = {0, 0};
  StagedProblem problem;
  problem.variables = {&x};
  problem.adams = {{&adam, {0.1f, 0.01f}, &StageLog::latent_learning_rate}};
  problem.evaluate = [&](bool gradient) {
    const size_t stage = adam.options.learning_rate == 0.1f ? 0 : 1;
    Evaluation value;
    value.terms.total = kDtmStages[stage == 0 ? 0 : 2][next[stage]++];
    value.finite = true;
    if (gradient) x.gradient.flat().setOnes();
    return value;
  };
  problem.early_stop = rule(10, 0.01);  // the window the counts below were worked out for
  std::vector<std::string> warnings;
  const std::vector<StageLog> logs =
      StagedOptimisation(problem).run({50, 50}, ProgressCallback(), warnings);
  REQUIRE(logs.size() == 2);
  CHECK(logs[0].planned_iterations == 50);
  CHECK(logs[0].losses.size() == 23);
  CHECK(logs[0].stopped_early);
  // Stage 2 measures progress from stage 1's first loss: from its own first it would run 46.
  CHECK(logs[1].planned_iterations == 50);
  CHECK(logs[1].losses.size() == 20);
  CHECK(logs[1].stopped_early);
  CHECK(adam.steps() == 23 + 20);  // every iteration run stepped, the stopping one included
  CHECK(warnings.empty());

  // A stage the rule settles only at its last iteration ran in full: not stopped early.
  next = {0, 0};
  const std::vector<StageLog> full =
      StagedOptimisation(problem).run({23}, ProgressCallback(), warnings);
  CHECK(full[0].losses.size() == 23);
  CHECK_FALSE(full[0].stopped_early);
}

TEST_CASE("early stop: on by default in the GAN inversion, off in the no-prior baseline") {
  const InversionOptions inversion;
  CHECK(inversion.early_stop.enabled);
  CHECK(inversion.early_stop.window == 5);
  CHECK(inversion.early_stop.tolerance == 0.01);
  CHECK_FALSE(direct_fit_inversion_options().early_stop.enabled);
  // The optimiser's own problem stays off unless a caller turns it on.
  CHECK_FALSE(StagedProblem().early_stop.enabled);
}
