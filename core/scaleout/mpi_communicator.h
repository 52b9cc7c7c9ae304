#pragma once
// The ranks of an MPI job (MPI_COMM_WORLD) as a Communicator; built only with MESHINV_WITH_MPI.
// Construction initialises MPI, destruction finalises it: one per process.
#include "core/scaleout/communicator.h"

namespace meshinv::scaleout {

class MpiCommunicator : public Communicator {
 public:
  MpiCommunicator();
  ~MpiCommunicator() override;
  MpiCommunicator(const MpiCommunicator&) = delete;
  MpiCommunicator& operator=(const MpiCommunicator&) = delete;

  int rank() const override { return rank_; }
  int size() const override { return size_; }
  void broadcast(std::string& text, int root) override;
  [[noreturn]] void abort(int exit_code) override;

 protected:
  void sum_floats(float* values, size_t count) override;
  void sum_doubles(double* values, size_t count) override;

 private:
  int rank_ = 0, size_ = 1;
};

}  // namespace meshinv::scaleout
