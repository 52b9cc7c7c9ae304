#pragma once
// SIGINT and SIGTERM on the command line: the first sets a flag that long work polls through
// cli_cancellation() (it then throws meshinv::Cancelled and unwinds through its staging folders'
// destructors, leaving nothing behind); a second one restores the default action and re-raises
// itself, so that a run that polls too rarely still ends at once. Only main installs them: core
// code and the MeshLab plugin never do.
#include "geometry/cancellation.h"

namespace meshinv::cli {

void install_cancellation_signals();

// The flag the handlers set (never set before install_cancellation_signals()).
const Cancellation& cli_cancellation();

// The signal that asked for cancellation (SIGINT or SIGTERM), 0 while none did.
int cancellation_signal();

}  // namespace meshinv::cli
