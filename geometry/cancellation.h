#pragma once
// Cooperative cancellation of long work (a reconstruction, a batch, a pseudo-GT build): the
// front end owns the flag (the command line sets it from its SIGINT/SIGTERM handlers, the MeshLab
// facade when the host's progress callback says stop) and long loops poll it between steps, so
// an interrupted run unwinds through its staging folders' destructors and leaves nothing behind.
// Core code never installs signal handlers.
#include <atomic>

#include "geometry/error.h"

namespace meshinv {

// Thrown by Cancellation::throw_if_requested(); front ends report it as "cancelled" (the command
// line exits with 128 + the signal's number).
class Cancelled : public Error {
 public:
  Cancelled() : Error("cancelled") {}
};

// A view of a flag someone else sets; default-constructed, it is never set.
class Cancellation {
 public:
  Cancellation() = default;
  explicit Cancellation(const std::atomic<bool>& flag) : flag_(&flag) {}
  bool requested() const { return flag_ != nullptr && flag_->load(std::memory_order_relaxed); }
  void throw_if_requested() const {
    if (requested()) throw Cancelled();
  }

 private:
  const std::atomic<bool>* flag_ = nullptr;
};

}  // namespace meshinv
