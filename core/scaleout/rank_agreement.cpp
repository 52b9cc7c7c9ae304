#include "core/scaleout/rank_agreement.h"

#include "geometry/error.h"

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

bool same_arguments_on_every_rank(Communicator& communicator, int argc, char** argv) {
  std::string arguments;
  for (int i = 1; i < argc; ++i) arguments += std::string(argv[i]) + '\0';
  const std::vector<int> differing = ranks_differing_from_first(communicator, arguments);
  if (differing.empty()) return true;
  if (communicator.rank() != 0) return false;
  std::string ranks;
  for (int r : differing) ranks += (ranks.empty() ? "" : ", ") + std::to_string(r);
  throw Error("the ranks of this mpirun disagree on the arguments: rank" +
              std::string(differing.size() > 1 ? "s " : " ") + ranks +
              " got other arguments than rank 0 (every rank must run the same command)");
}

}  // namespace meshinv::scaleout
