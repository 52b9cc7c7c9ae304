#include "core/scaleout/communicator.h"

#include <chrono>
#include <cstdlib>

namespace meshinv::scaleout {
namespace {

template <typename Sum>
void counted(CommunicationCounters& counters, size_t bytes, Sum&& sum) {
  const auto start = std::chrono::steady_clock::now();
  sum();
  counters.seconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  counters.bytes += int64_t(bytes);
  ++counters.reductions;
}

}  // namespace

void Communicator::all_reduce_sum(float* values, size_t count) {
  counted(counters_, count * sizeof(float), [&] { sum_floats(values, count); });
}

void Communicator::all_reduce_sum(double* values, size_t count) {
  counted(counters_, count * sizeof(double), [&] { sum_doubles(values, count); });
}

void SingleProcessCommunicator::abort(int exit_code) { std::exit(exit_code); }

Communicator& single_process_communicator() {
  static SingleProcessCommunicator communicator;
  return communicator;
}

}  // namespace meshinv::scaleout
