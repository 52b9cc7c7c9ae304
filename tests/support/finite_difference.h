#pragma once
// Central differences for the gradient checks of the loss tests.
#include <functional>

namespace meshinv::test {

// d loss / d x by central differences of step ±h around x, dividing by the step the float
// actually took (so the rounding of x ± h costs no accuracy). x is restored.
inline double central_difference(float& x, float h, const std::function<double()>& loss) {
  const float saved = x;
  x = saved + h;
  const float up = x;
  const double loss_up = loss();
  x = saved - h;
  const float down = x;
  const double loss_down = loss();
  x = saved;
  return (loss_up - loss_down) / (double(up) - double(down));
}

inline double central_difference(double& x, double h, const std::function<double()>& loss) {
  const double saved = x;
  x = saved + h;
  const double loss_up = loss();
  x = saved - h;
  const double loss_down = loss();
  x = saved;
  return (loss_up - loss_down) / (2 * h);
}

}  // namespace meshinv::test
