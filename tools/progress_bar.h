#pragma once
// The progress display of the long commands, on stderr: redrawn at most 10 times a second on a
// terminal. Counted work (items of a batch) gets one bar, in logs (not a terminal) one line per
// tenth of the work; an inversion's phases ("camera", "init", "stage 1", …) get one bar each with
// the loss, in logs one line per finished phase, or (--json-progress) one JSON object per update
// on stdout. Thread-safe.
#include <chrono>
#include <mutex>
#include <string>

#include "core/inversion/inverter.h"

namespace meshinv::cli {

class ProgressBar {
 public:
  ProgressBar(std::string label, int total, bool quiet);
  // For an inversion's phases (operator()); `json`: as JSON lines on stdout instead of the bar.
  static ProgressBar for_phases(bool quiet, bool json);

  // `done` of `total` items finished; `note` (e.g. the throughput) is shown after the bar.
  void update(int done, const std::string& note = "");
  // An inversion's progress (an inversion::ProgressCallback, through std::ref).
  void operator()(const inversion::Progress& progress);

 private:
  enum class Style { counted, phases, json };
  ProgressBar(Style style, std::string label, int total, bool quiet);
  // Draws the bar unless the style's rate limit says to skip; `mutex_` held.
  void draw(int done, const std::string& note);

  Style style_;
  std::string label_;
  int total_;
  bool quiet_, tty_;
  int last_decile_ = -1;
  std::chrono::steady_clock::time_point last_{};
  std::mutex mutex_;
};

}  // namespace meshinv::cli
