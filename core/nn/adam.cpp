#include "core/nn/adam.h"

#include <cmath>

#include "geometry/error.h"

namespace meshinv::nn {

Adam::Adam(std::vector<Parameter*> parameters, const AdamOptions& adam_options)
    : options(adam_options), parameters_(std::move(parameters)) {
  for (const Parameter* p : parameters_) {
    first_.push_back(Eigen::VectorXf::Zero(p->value.size()));
    second_.push_back(Eigen::VectorXf::Zero(p->value.size()));
  }
}

void Adam::step() {
  ++steps_;
  const float b1 = options.beta1, b2 = options.beta2;
  const float step_size = options.learning_rate / (1.0f - std::pow(b1, float(steps_)));
  const float root_correction = std::sqrt(1.0f - std::pow(b2, float(steps_)));
  for (size_t i = 0; i < parameters_.size(); ++i) {
    const auto g = parameters_[i]->gradient.flat().array();
    first_[i].array() = b1 * first_[i].array() + (1.0f - b1) * g;
    second_[i].array() = b2 * second_[i].array() + (1.0f - b2) * g.square();
    parameters_[i]->value.flat().array() -=
        step_size * first_[i].array() /
        (second_[i].array().sqrt() / root_correction + options.epsilon);
  }
}

void Adam::restore(int steps, std::vector<Eigen::VectorXf> first,
                   std::vector<Eigen::VectorXf> second) {
  if (steps < 0 || first.size() != parameters_.size() || second.size() != parameters_.size()) {
    throw Error("Adam state: expected moments of " + std::to_string(parameters_.size()) +
                " parameters");
  }
  for (size_t i = 0; i < parameters_.size(); ++i) {
    if (first[i].size() != parameters_[i]->value.size() ||
        second[i].size() != parameters_[i]->value.size()) {
      throw Error("Adam state: the moments of " + parameters_[i]->name + " have the wrong size");
    }
  }
  steps_ = steps;
  first_ = std::move(first);
  second_ = std::move(second);
}

void Adam::zero_gradients() {
  for (Parameter* p : parameters_) p->gradient.set_zero();
}

}  // namespace meshinv::nn
