#include "core/train/sample_grid_file.h"

#include <filesystem>

#include "geometry/image_io.h"
#include "geometry/output_folder.h"
#include "geometry/template_sphere.h"

namespace meshinv::train {

std::string write_sample_grid_file(const std::string& output, prior::Generator& generator,
                                   int template_rings, const SampleGridOptions& options) {
  const Mesh sphere = make_template_sphere(template_rings);
  OutputFolder folder(output);
  const std::string path = (std::filesystem::path(output) / "grid.png").string();
  write_image(path, sample_grid(generator, sphere, options));
  folder.keep();
  return path;
}

}  // namespace meshinv::train
