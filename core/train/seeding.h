#pragma once
// Seeds derived from (seed, counter) with splitmix64's mixing function, so that what an
// iteration or an epoch draws depends on its number alone (exact resume, gan_trainer.h).
#include <cstdint>

namespace meshinv::train {

inline uint64_t mix_seed(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

inline uint64_t derived_seed(uint64_t seed, uint64_t counter) {
  return mix_seed(seed ^ mix_seed(counter));
}

}  // namespace meshinv::train
