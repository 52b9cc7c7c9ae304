#include "core/prior/template_rings.h"

#include "core/prior/generator_config.h"
#include "geometry/error.h"

namespace meshinv::prior {

int checked_template_rings(int rings, const std::string& source) {
  if (rings != kCubTemplateRings && rings != kCarTemplateRings) {
    throw Error(source + " must be 16 (CUB) or 31 (cars), got " + std::to_string(rings));
  }
  return rings;
}

}  // namespace meshinv::prior
