#pragma once
// What an inversion (Inverter, DirectFitter) is doing, for progress displays: the camera search,
// the z initialisation and each stage of the staged optimisation report through one callback.
#include <functional>
#include <string>

namespace meshinv::inversion {

struct Progress {
  std::string phase;  // "camera", "init", "stage 1", …
  int step = 0, steps = 0;
  double loss = 0;
};
using ProgressCallback = std::function<void(const Progress&)>;

}  // namespace meshinv::inversion
