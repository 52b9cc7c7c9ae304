#include "core/train/gradient_sum.h"

#include <algorithm>

namespace meshinv::train {

void sum_gradients_over_ranks(const std::vector<nn::Parameter*>& parameters,
                              scaleout::Communicator& communicator, std::vector<float>& buffer) {
  if (communicator.size() == 1) return;
  size_t total = 0;
  for (const nn::Parameter* p : parameters) total += size_t(p->gradient.size());
  buffer.resize(total);
  size_t offset = 0;
  for (const nn::Parameter* p : parameters) {
    std::copy(p->gradient.data(), p->gradient.data() + p->gradient.size(), buffer.data() + offset);
    offset += size_t(p->gradient.size());
  }
  communicator.all_reduce_sum(buffer.data(), buffer.size());
  offset = 0;
  for (nn::Parameter* p : parameters) {
    std::copy(buffer.data() + offset, buffer.data() + offset + p->gradient.size(),
              p->gradient.data());
    offset += size_t(p->gradient.size());
  }
}

}  // namespace meshinv::train
