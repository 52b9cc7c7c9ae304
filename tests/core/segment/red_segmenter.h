#pragma once
// A segmenter file whose output is known, for tests that need IS-Net's file format but no
// download: a 1 × 1 convolution reading the red channel, then the sigmoid, on a 64² input. A pure
// red pixel ((255 − 128)/256 ≈ 0.5 after normalisation) comes out at sigmoid(20·0.5 − 0.3) ≈ 1, a
// black one at sigmoid(−10.3) ≈ 0: the photo's red channel draws the mask.
#include <string>

#include "tests/test_support.h"

namespace meshinv::test {

// Writes it as `folder`/red.safetensors and returns the path.
std::string write_red_segmenter(const ScratchFolder& folder);

}  // namespace meshinv::test
