#pragma once
// The sample grid as a file of its own (meshinv generate --grid): grid.png in an output folder.
#include <string>

#include "core/prior/generator.h"
#include "core/train/sample_grid.h"

namespace meshinv::train {

// Each code is one 128-pixel row of the grid picture; 64 rows make 8192 pixels, render's bound.
inline constexpr int kMaxGridSamples = 64;

// Writes sample_grid() of `generator` on the template of `template_rings` rings as grid.png in
// the folder `output` (made if missing, removed again if it was made and the writing fails) and
// returns the picture's path.
std::string write_sample_grid_file(const std::string& output, prior::Generator& generator,
                                   int template_rings, const SampleGridOptions& options);

}  // namespace meshinv::train
