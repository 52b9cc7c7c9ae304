#include "core/pseudogt/asset_shards.h"

#include <map>
#include <string>

namespace meshinv::pseudogt {

std::vector<size_t> asset_numbers(const std::vector<PseudoGtInput>& inputs) {
  std::map<std::string, size_t> number_of;
  std::vector<size_t> numbers;
  for (const PseudoGtInput& input : inputs) {
    numbers.push_back(number_of.emplace(input.asset, number_of.size()).first->second);
  }
  return numbers;
}

std::vector<PseudoGtInput> shard_inputs(const std::vector<PseudoGtInput>& inputs,
                                        const scaleout::Shard& shard) {
  const std::vector<size_t> numbers = asset_numbers(inputs);
  std::vector<PseudoGtInput> owned;
  for (size_t i = 0; i < inputs.size(); ++i) {
    if (shard.owns(numbers[i])) owned.push_back(inputs[i]);
  }
  return owned;
}

}  // namespace meshinv::pseudogt
