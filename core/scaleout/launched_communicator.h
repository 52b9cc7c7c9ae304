#pragma once
// The communicator of how this process was started: an MpiCommunicator under `mpirun` (Open
// MPI sets OMPI_COMM_WORLD_SIZE in every rank's environment), else the single process.
#include <memory>

#include "core/scaleout/communicator.h"
#include "core/scaleout/shard.h"

namespace meshinv::scaleout {

// Whether this build has MPI (CMake's MESHINV_WITH_MPI found it).
bool built_with_mpi();

// Throws meshinv::Error when started by mpirun but built without MPI: each rank would train the
// whole run alone and overwrite the others' files.
std::unique_ptr<Communicator> launched_communicator(const EnvironmentLookup& environment);

}  // namespace meshinv::scaleout
