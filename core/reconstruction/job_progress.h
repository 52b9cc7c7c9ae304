#pragma once
// How far a reconstruction job is, as one never-decreasing fraction of its work, for front ends
// that show a single percentage (the MeshLab facade): each phase of the inversion ("camera",
// "init", "stage k", "refine") weighted by its cost in objective evaluations (a stage iteration is
// a forward and a backward pass, a z candidate a forward pass, a camera refinement step about one).
#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "core/inversion/inversion_options.h"
#include "core/inversion/inverter.h"
#include "geometry/cancellation.h"

namespace meshinv::reconstruction {

class JobProgress {
 public:
  JobProgress(const inversion::InversionOptions& options, bool estimates_camera);
  // The fraction of the inversion done at `progress`, in [0, 1].
  double fraction(const inversion::Progress& progress) const;
  // What the phase of `progress` does, for a user.
  static std::string describe(const inversion::Progress& progress);
  // Whether `progress` ends the last phase (what follows is writing the files).
  bool ends_inversion(const inversion::Progress& progress) const;

 private:
  struct Phase {
    std::string name;
    double weight;
  };
  std::vector<Phase> phases_;
  double total_ = 0;
};

// A job's progress for a host that shows one percentage and may answer "stop" (false): the steps
// before the inversion up to `start` %, the inversion's phases between, the writing of the files
// from `end` %. Never decreasing; a "stop" sets cancellation().
class JobPercentMeter {
 public:
  using Report = std::function<bool(int percent, const std::string& what)>;
  JobPercentMeter(const Report& report, const inversion::InversionOptions& options,
                  bool estimates_camera, int start, int end);

  Cancellation cancellation() const { return Cancellation(stop_); }
  void report(int percent, const std::string& what);
  // An inversion::ProgressCallback, through std::ref.
  void operator()(const inversion::Progress& progress);

 private:
  Report report_;
  JobProgress job_;
  int start_, end_;
  int last_percent_ = 0;
  std::string last_what_;
  std::atomic<bool> stop_{false};
};

}  // namespace meshinv::reconstruction
