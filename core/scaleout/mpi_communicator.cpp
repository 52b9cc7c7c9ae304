#include "core/scaleout/mpi_communicator.h"

#include <mpi.h>

#include <cstdint>
#include <limits>
#include <vector>

#include "geometry/error.h"

namespace meshinv::scaleout {
namespace {

void check(int result, const char* call) {
  if (result != MPI_SUCCESS) throw Error(std::string("MPI: ") + call + " failed");
}

// Reduce to rank 0, then broadcast, rather than MPI_Allreduce: an all-reduce may add in another
// order on each rank (recursive doubling), and ranks whose weights differ in the last bit drift
// apart over a training run.
template <typename T>
void reduce_then_broadcast(T* values, size_t count, MPI_Datatype type, int rank) {
  if (count > size_t(std::numeric_limits<int>::max())) throw Error("MPI: sum of too many values");
  if (rank == 0) {
    check(MPI_Reduce(MPI_IN_PLACE, values, int(count), type, MPI_SUM, 0, MPI_COMM_WORLD),
          "MPI_Reduce");
  } else {
    check(MPI_Reduce(values, nullptr, int(count), type, MPI_SUM, 0, MPI_COMM_WORLD), "MPI_Reduce");
  }
  check(MPI_Bcast(values, int(count), type, 0, MPI_COMM_WORLD), "MPI_Bcast");
}

}  // namespace

MpiCommunicator::MpiCommunicator() {
  check(MPI_Init(nullptr, nullptr), "MPI_Init");
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiCommunicator::~MpiCommunicator() { MPI_Finalize(); }

void MpiCommunicator::broadcast(std::string& text, int root) {
  uint64_t length = text.size();
  check(MPI_Bcast(&length, 1, MPI_UINT64_T, root, MPI_COMM_WORLD), "MPI_Bcast");
  if (length > uint64_t(std::numeric_limits<int>::max())) throw Error("MPI: broadcast too long");
  text.resize(size_t(length));
  check(MPI_Bcast(text.data(), int(length), MPI_CHAR, root, MPI_COMM_WORLD), "MPI_Bcast");
}

void MpiCommunicator::abort(int exit_code) {
  MPI_Abort(MPI_COMM_WORLD, exit_code);
  std::exit(exit_code);  // MPI_Abort does not return; the compiler does not know that
}

void MpiCommunicator::sum_floats(float* values, size_t count) {
  reduce_then_broadcast(values, count, MPI_FLOAT, rank_);
}

void MpiCommunicator::sum_doubles(double* values, size_t count) {
  reduce_then_broadcast(values, count, MPI_DOUBLE, rank_);
}

}  // namespace meshinv::scaleout
