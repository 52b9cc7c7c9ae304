#include "core/scaleout/rank_agreement.h"

namespace meshinv::scaleout {

std::vector<int> ranks_where(Communicator& communicator, bool flag) {
  std::vector<double> flags(size_t(communicator.size()), 0.0);
  flags[size_t(communicator.rank())] = flag ? 1.0 : 0.0;
  communicator.all_reduce_sum(flags.data(), flags.size());
  std::vector<int> ranks;
  for (size_t r = 0; r < flags.size(); ++r) {
    if (flags[r] > 0) ranks.push_back(int(r));
  }
  return ranks;
}

std::vector<int> ranks_differing_from_first(Communicator& communicator, const std::string& text) {
  std::string first = text;
  communicator.broadcast(first, 0);
  return ranks_where(communicator, first != text);
}

}  // namespace meshinv::scaleout
