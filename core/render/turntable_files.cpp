#include "core/render/turntable_files.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "core/render/turntable.h"
#include "geometry/atomic_output.h"
#include "geometry/contact_sheet.h"
#include "geometry/image_io.h"

namespace meshinv::render {

void write_turntable_files(const MeshArrays& mesh, const PlanarMap& texture,
                           const RenderSettings& settings, int views,
                           const std::string& sheet_path) {
  const std::vector<Image> pictures = render_turntable(mesh, texture, settings, views);
  const std::vector<TurntableView> cameras = turntable_views(views);
  const std::filesystem::path sheet(sheet_path);
  StagedOutput staged;
  for (size_t k = 0; k < pictures.size(); ++k) {
    char suffix[16];
    std::snprintf(suffix, sizeof suffix, "_%03d", cameras[k].azimuth_degrees);
    write_image(staged, (sheet.parent_path() / (sheet.stem().string() + suffix + ".png")).string(),
                pictures[k]);
  }
  const int columns = views >= 12 ? 4 : std::max(1, views);
  write_image(staged, sheet_path, contact_sheet(pictures, columns));
  staged.commit();
}

}  // namespace meshinv::render
