#pragma once
// The turntable as files (meshinv render --views): one PNG per view beside the contact sheet.
#include <string>

#include "core/render/render_settings.h"
#include "geometry/mesh_arrays.h"
#include "geometry/planar_map.h"

namespace meshinv::render {

// Renders `views` turntable views and writes each as <stem>_<azimuth, 3 digits>.png beside
// `sheet_path`, and the contact sheet of them (4 columns from 12 views on, else one row) at
// `sheet_path`: every file appears, or none does.
void write_turntable_files(const MeshArrays& mesh, const PlanarMap& texture,
                           const RenderSettings& settings, int views,
                           const std::string& sheet_path);

}  // namespace meshinv::render
