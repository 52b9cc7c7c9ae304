#include "core/scaleout/launched_communicator.h"

#include "geometry/error.h"
#ifdef MESHINV_WITH_MPI
#include "core/scaleout/mpi_communicator.h"
#endif

namespace meshinv::scaleout {
namespace {

// A rank of an mpirun job of more than one process.
bool launched_by_mpirun(const EnvironmentLookup& environment) {
  const std::optional<std::string> size = environment("OMPI_COMM_WORLD_SIZE");
  return size && *size != "1";
}

}  // namespace

bool built_with_mpi() {
#ifdef MESHINV_WITH_MPI
  return true;
#else
  return false;
#endif
}

std::unique_ptr<Communicator> launched_communicator(const EnvironmentLookup& environment) {
  if (!launched_by_mpirun(environment)) return std::make_unique<SingleProcessCommunicator>();
#ifdef MESHINV_WITH_MPI
  return std::make_unique<MpiCommunicator>();
#else
  throw Error(
      "started by mpirun, but this meshinv was built without MPI (configure with "
      "-DMESHINV_WITH_MPI=ON and libopenmpi-dev installed)");
#endif
}

}  // namespace meshinv::scaleout
