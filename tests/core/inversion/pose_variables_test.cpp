#include "core/inversion/pose_variables.h"

#include <doctest/doctest.h>

#include "core/inversion/inversion_options.h"

using namespace meshinv;
using namespace meshinv::inversion;

TEST_CASE("pose variables hold a camera as the reference's parameters and take its gradient") {
  WeakPerspectiveCamera<float> camera;
  camera.scale = 0.8f;
  camera.tx = 0.1f;
  camera.ty = -0.25f;
  camera.quaternion = {0.9f, 0.1f, -0.3f, 0.2f};  // held raw, not normalised
  PoseVariables pose;
  pose.set(camera);
  CHECK(pose.camera().to_vector() == camera.to_vector());
  const std::vector<nn::Parameter*> parameters = pose.parameters();
  REQUIRE(parameters.size() == 3);
  CHECK(parameters[0]->value.size() == 1);
  REQUIRE(parameters[1]->value.size() == 3);
  CHECK(parameters[1]->value.data()[2] == 0.0f);  // the translation's z has no effect
  CHECK(parameters[2]->value.size() == 4);

  Eigen::Matrix<float, 7, 1> gradient;
  gradient << 1, 2, 3, 4, 5, 6, 7;
  parameters[1]->gradient.data()[2] = 9;
  pose.set_gradient(gradient);
  CHECK(parameters[0]->gradient.data()[0] == 1);
  CHECK(parameters[1]->gradient.data()[0] == 2);
  CHECK(parameters[1]->gradient.data()[1] == 3);
  CHECK(parameters[1]->gradient.data()[2] == 0);
  CHECK(parameters[2]->gradient.flat() == gradient.tail<4>());

  // One Adam step with the inversion's betas moves every coordinate by its learning rate.
  nn::AdamOptions options = inversion_adam_options();
  CHECK(options.beta1 == kAdamBeta1);
  CHECK(options.beta2 == kAdamBeta2);
  options.learning_rate = 0.01f;
  nn::Adam adam(parameters, options);
  adam.step();
  CHECK(pose.camera().scale == doctest::Approx(0.79f));
  CHECK(pose.camera().tx == doctest::Approx(0.09f));
  CHECK(pose.camera().quaternion[3] == doctest::Approx(0.19f));
}
