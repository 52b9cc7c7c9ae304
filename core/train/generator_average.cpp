#include "core/train/generator_average.h"

#include <cmath>

#include "geometry/error.h"

namespace meshinv::train {
namespace {

constexpr int64_t kFirstWarmEpochs = 10, kSecondWarmEpochs = 100;  // method-reference §7

void check_same(const std::vector<nn::StateEntry>& a, const std::vector<nn::StateEntry>& b) {
  if (a.size() != b.size()) throw Error("generator average: the states differ in length");
  for (size_t i = 0; i < a.size(); ++i) {
    if (a[i].name != b[i].name || a[i].tensor->shape() != b[i].tensor->shape()) {
      throw Error("generator average: entry " + a[i].name + " does not match " + b[i].name);
    }
  }
}

}  // namespace

double average_decay(int64_t epoch, double alpha) {
  if (epoch < kFirstWarmEpochs) return std::pow(alpha, 100.0);
  if (epoch < kSecondWarmEpochs) return std::pow(alpha, 10.0);
  return alpha;
}

void update_average(const std::vector<nn::StateEntry>& average,
                    const std::vector<nn::StateEntry>& current, double decay) {
  check_same(average, current);
  const float beta = float(decay);
  for (size_t i = 0; i < average.size(); ++i) {
    average[i].tensor->flat() =
        beta * average[i].tensor->flat() + (1.0f - beta) * current[i].tensor->flat();
  }
}

void copy_state(const std::vector<nn::StateEntry>& destination,
                const std::vector<nn::StateEntry>& source) {
  check_same(destination, source);
  for (size_t i = 0; i < source.size(); ++i) *destination[i].tensor = *source[i].tensor;
}

}  // namespace meshinv::train
