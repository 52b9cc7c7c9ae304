#pragma once
// The processes of a data-parallel run (issue 21: `mpirun -np R meshinv train`) as training sees
// them: this process's rank, the rank count, sums over every rank and a broadcast. Training
// depends on this interface alone, so meshinv builds and trains without MPI: one process is the
// SingleProcessCommunicator, an MPI job the MpiCommunicator (mpi_communicator.h, built with
// MESHINV_WITH_MPI), and launched_communicator.h picks between them at run time.
//
// The sums are collective: every rank calls them in the same order with the same counts. Every
// rank receives the same bits (rank 0 sums, then broadcasts), so replicated weights stay
// identical across ranks.
#include <cstddef>
#include <cstdint>
#include <string>

namespace meshinv::scaleout {

// What the sums cost so far, for the throughput figures (docs/performance.md).
struct CommunicationCounters {
  int64_t reductions = 0;  // calls of all_reduce_sum
  int64_t bytes = 0;       // payload of those calls, per rank
  double seconds = 0;      // wall time in them, waiting for the slowest rank included
};

class Communicator {
 public:
  virtual ~Communicator() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;

  // values[0, count) ← their sum over every rank, in place.
  void all_reduce_sum(float* values, size_t count);
  void all_reduce_sum(double* values, size_t count);
  // `text` ← rank `root`'s text on every rank.
  virtual void broadcast(std::string& text, int root) = 0;
  // Ends every rank of the run with `exit_code` (a rank that fails while the others wait in a
  // sum cannot let them continue).
  [[noreturn]] virtual void abort(int exit_code) = 0;

  const CommunicationCounters& counters() const { return counters_; }

 protected:
  virtual void sum_floats(float* values, size_t count) = 0;
  virtual void sum_doubles(double* values, size_t count) = 0;

 private:
  CommunicationCounters counters_;
};

// The whole run in this process: sums are the values themselves.
class SingleProcessCommunicator : public Communicator {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  void broadcast(std::string&, int) override {}
  [[noreturn]] void abort(int exit_code) override;

 protected:
  void sum_floats(float*, size_t) override {}
  void sum_doubles(double*, size_t) override {}
};

// The process-wide single-process communicator (training's default).
Communicator& single_process_communicator();

}  // namespace meshinv::scaleout
