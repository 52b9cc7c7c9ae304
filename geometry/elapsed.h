#pragma once
// Wall-clock seconds since a stage began, for the timings of reports (steady: never negative).
#include <chrono>

namespace meshinv {

inline double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace meshinv
