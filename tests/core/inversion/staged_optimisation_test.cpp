// The staged optimisation shared by the inversion and the no-prior baseline, on a quadratic
// f(x, y) = Σ (x − a)² + Σ (y − b)² computed in float (as the objectives are, so a huge learning
// rate overflows it to a real infinity) and optimised by two nn::Adams.
#include "core/inversion/staged_optimisation.h"

#include <doctest/doctest.h>

#include <cmath>
#include <vector>

using namespace meshinv;
using namespace meshinv::inversion;

namespace {

// Far beyond any step the tests' finite learning rates take: (3e38)² overflows float.
constexpr float kOverflowRate = 3e38f;

struct Quadratic {
  Quadratic() {
    x.resize({1, 3, 1, 1});
    y.resize({1, 2, 1, 1});
    x.value.flat() << 1.0f, -2.0f, 0.5f;
    y.value.flat() << 0.25f, 3.0f;
    a << 0.3f, 0.1f, -0.7f;
    b << -1.0f, 2.0f;
  }

  // The objective at the current values, its gradient into x and y when asked and finite.
  Evaluation evaluate(bool gradient) {
    const Eigen::VectorXf dx = x.value.flat() - a, dy = y.value.flat() - b;
    const float total = dx.squaredNorm() + dy.squaredNorm();
    Evaluation evaluation;
    evaluation.terms.total = total;
    evaluation.finite = std::isfinite(total);
    if (gradient && evaluation.finite) {
      x.gradient.flat() = 2 * dx;
      y.gradient.flat() = 2 * dy;
    }
    evaluated_at.push_back(x.value.flat());
    return evaluation;
  }

  nn::Parameter x, y;
  Eigen::Vector3f a;
  Eigen::Vector2f b;
  std::vector<Eigen::VectorXf> evaluated_at;  // x at each evaluation, in call order
};

// The problem over `quadratic` with an Adam for x (rates logged as the latent's) and one for y
// (logged as the pose's; `step_y` false keeps y fixed).
struct Setup {
  Setup(Quadratic& quadratic, std::vector<float> x_rates, std::vector<float> y_rates,
        bool step_y = true)
      : x_adam({&quadratic.x}, nn::AdamOptions{}), y_adam({&quadratic.y}, nn::AdamOptions{}) {
    problem.variables = {&quadratic.x, &quadratic.y};
    problem.adams = {{&x_adam, std::move(x_rates), &StageLog::latent_learning_rate},
                     {&y_adam, std::move(y_rates), &StageLog::pose_learning_rate, step_y}};
    problem.evaluate = [&quadratic](bool gradient) { return quadratic.evaluate(gradient); };
  }
  nn::Adam x_adam, y_adam;
  StagedProblem problem;
};

}  // namespace

TEST_CASE("staged optimisation runs each stage at its rates and records every iteration") {
  Quadratic quadratic;
  Setup setup(quadratic, {0.1f, 0.05f}, {0.02f, 0.01f});
  std::vector<Progress> progress;
  std::vector<std::string> warnings;
  StagedOptimisation optimisation(setup.problem);
  const std::vector<StageLog> logs = optimisation.run(
      {3, 2}, [&](const Progress& p) { progress.push_back(p); }, warnings);

  // The same optimisation by hand: losses before each update, x's Adam then y's.
  Quadratic replay;
  nn::AdamOptions options;
  nn::Adam x_adam({&replay.x}, options), y_adam({&replay.y}, options);
  std::vector<std::vector<double>> expected(2);
  const float x_rates[] = {0.1f, 0.05f}, y_rates[] = {0.02f, 0.01f};
  for (int stage = 0; stage < 2; ++stage) {
    x_adam.options.learning_rate = x_rates[stage];
    y_adam.options.learning_rate = y_rates[stage];
    for (int i = 0; i < (stage == 0 ? 3 : 2); ++i) {
      expected[size_t(stage)].push_back(replay.evaluate(true).terms.total);
      x_adam.step();
      y_adam.step();
    }
  }

  CHECK(warnings.empty());
  REQUIRE(logs.size() == 2);
  CHECK(logs[0].latent_learning_rate == 0.1f);
  CHECK(logs[0].pose_learning_rate == 0.02f);
  CHECK(logs[1].latent_learning_rate == 0.05f);
  CHECK(logs[1].pose_learning_rate == 0.01f);
  CHECK(setup.x_adam.options.learning_rate == 0.05f);  // the last stage's rate stays set
  for (size_t stage = 0; stage < 2; ++stage) {
    CHECK(logs[stage].warning.empty());
    CHECK(logs[stage].seconds >= 0);
    REQUIRE(logs[stage].losses.size() == expected[stage].size());
    for (size_t i = 0; i < expected[stage].size(); ++i) {
      CHECK(logs[stage].losses[i].total == expected[stage][i]);  // bit-identical to the replay
    }
  }
  CHECK(logs[1].losses.back().total < logs[0].losses.front().total);
  CHECK(quadratic.x.value.flat() == replay.x.value.flat());
  CHECK(quadratic.y.value.flat() == replay.y.value.flat());

  // Progress after every step: "stage k", the step of the stage's count, its loss.
  REQUIRE(progress.size() == 5);
  CHECK(progress[0].phase == "stage 1");
  CHECK(progress[2].step == 3);
  CHECK(progress[2].steps == 3);
  CHECK(progress[3].phase == "stage 2");
  CHECK(progress[3].step == 1);
  CHECK(progress[4].steps == 2);
  CHECK(progress[4].loss == logs[1].losses[1].total);

  // The objective's last evaluation was at the returned state.
  std::vector<std::string> final_warnings;
  const LossTerms final_losses = optimisation.final_losses(final_warnings);
  CHECK(final_warnings.empty());
  CHECK(final_losses.total == replay.evaluate(false).terms.total);
  CHECK(quadratic.evaluated_at.back() == replay.x.value.flat());
}

TEST_CASE("staged optimisation keeps the variables of an Adam that does not step") {
  Quadratic quadratic;
  const Eigen::VectorXf y = quadratic.y.value.flat(), x = quadratic.x.value.flat();
  Setup setup(quadratic, {0.1f}, {0.1f}, false);
  std::vector<std::string> warnings;
  const std::vector<StageLog> logs =
      StagedOptimisation(setup.problem).run({4}, ProgressCallback(), warnings);
  REQUIRE(logs.size() == 1);
  CHECK(logs[0].losses.size() == 4);
  CHECK(logs[0].pose_learning_rate == 0.1f);  // recorded even when the Adam is off
  CHECK(quadratic.y.value.flat() == y);
  CHECK(quadratic.x.value.flat() != x);
  CHECK(setup.y_adam.steps() == 0);
  CHECK(setup.x_adam.steps() == 4);
}

TEST_CASE("a non-finite objective restores the last finite state and stops only its stage") {
  Quadratic quadratic;
  // Stage 2's first step overflows x: its second evaluation is infinite.
  Setup setup(quadratic, {0.1f, kOverflowRate, 0.01f}, {0.01f, 0.01f, 0.01f});
  std::vector<std::string> warnings;
  std::vector<Progress> progress;
  const std::vector<StageLog> logs =
      StagedOptimisation(setup.problem)
          .run(
              {2, 3, 2}, [&](const Progress& p) { progress.push_back(p); }, warnings);
  REQUIRE(logs.size() == 3);
  CHECK(logs[0].losses.size() == 2);
  CHECK(logs[0].warning.empty());
  CHECK(logs[1].losses.size() == 1);
  const std::string warning =
      "stage 2 stopped at iteration 2: the objective or its gradient is not finite; the last "
      "finite state was restored";
  CHECK(logs[1].warning == warning);
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0] == warning);
  // Evaluations: 2 in stage 1, 2 in stage 2 (the second at the overflowed x), 2 in stage 3.
  REQUIRE(quadratic.evaluated_at.size() == 6);
  CHECK(quadratic.evaluated_at[3].cwiseAbs().maxCoeff() > 1e37f);  // or infinite
  // Stage 3 starts from the restored state: where stage 2's only finite evaluation was.
  CHECK(quadratic.evaluated_at[4] == quadratic.evaluated_at[2]);
  CHECK(logs[2].losses.size() == 2);
  CHECK(logs[2].losses[0].total == logs[1].losses[0].total);
  CHECK(logs[2].warning.empty());
  CHECK(progress.size() == 5);  // no progress for the stopped iteration
}

TEST_CASE("the final losses restore the last finite state when the last step overflowed") {
  Quadratic quadratic;
  Setup setup(quadratic, {0.1f, kOverflowRate}, {0.01f, 0.01f});
  std::vector<std::string> warnings;
  StagedOptimisation optimisation(setup.problem);
  const std::vector<StageLog> logs = optimisation.run({2, 1}, ProgressCallback(), warnings);
  CHECK(warnings.empty());  // the overflowing step was the last one: no stage saw it
  REQUIRE(logs.size() == 2);
  REQUIRE(logs[1].losses.size() == 1);
  const Eigen::VectorXf last_finite = quadratic.evaluated_at.back();
  CHECK(!std::isfinite(quadratic.evaluate(false).terms.total));

  const LossTerms final_losses = optimisation.final_losses(warnings);
  REQUIRE(warnings.size() == 1);
  CHECK(warnings[0] == "the final state is not finite; the last finite state was restored");
  CHECK(quadratic.x.value.flat() == last_finite);
  CHECK(final_losses.total == logs[1].losses[0].total);
  CHECK(quadratic.evaluated_at.back() == last_finite);  // the last evaluation: the final state
}

TEST_CASE("staged optimisation from a state restores that state when the first step fails") {
  Quadratic quadratic;
  const Eigen::VectorXf start = quadratic.x.value.flat();
  Setup setup(quadratic, {kOverflowRate}, {0.01f});
  std::vector<std::string> warnings;
  StagedOptimisation optimisation(setup.problem);
  const std::vector<StageLog> logs = optimisation.run({5}, ProgressCallback(), warnings);
  REQUIRE(logs.size() == 1);
  CHECK(logs[0].losses.size() == 1);
  CHECK(logs[0].warning.find("stage 1 stopped at iteration 2") == 0);
  CHECK(quadratic.x.value.flat() == start);
}
