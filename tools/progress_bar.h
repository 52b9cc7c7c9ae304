#pragma once
// A progress bar on stderr for long batch commands: redrawn at most 10 times a second on a
// terminal; in logs (not a terminal) one line per tenth of the work. Thread-safe.
#include <chrono>
#include <mutex>
#include <string>

namespace meshinv::cli {

class ProgressBar {
 public:
  ProgressBar(std::string label, int total, bool quiet);
  // `done` of `total` items finished; `note` (e.g. the throughput) is shown after the bar.
  void update(int done, const std::string& note = "");

 private:
  std::string label_;
  int total_;
  bool quiet_, tty_;
  int last_decile_ = -1;
  std::chrono::steady_clock::time_point last_{};
  std::mutex mutex_;
};

}  // namespace meshinv::cli
