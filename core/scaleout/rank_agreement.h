#pragma once
// Collective checks of a data-parallel run's start (issue 21), so that a problem ends every rank
// with one clear message instead of leaving the others waiting in a sum: every rank calls them,
// in the same order.
#include <string>
#include <vector>

#include "core/scaleout/communicator.h"

namespace meshinv::scaleout {

// The ranks (ascending) that pass `flag` true.
std::vector<int> ranks_where(Communicator& communicator, bool flag);
// The ranks whose `text` differs from rank 0's.
std::vector<int> ranks_differing_from_first(Communicator& communicator, const std::string& text);

// Whether every rank runs the same command line (argv[1..argc-1]): ranks with other arguments
// would train another model and wait forever in sums of other sizes. When they differ, rank 0
// throws meshinv::Error naming them and the others return false (to exit non-zero quietly).
bool same_arguments_on_every_rank(Communicator& communicator, int argc, char** argv);

}  // namespace meshinv::scaleout
