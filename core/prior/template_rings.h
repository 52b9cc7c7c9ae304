#pragma once
// The templates the mesh maps deform: the models and the no-prior baseline know only two, the
// CUB sphere of 16 rings and the cars' of 31 (generator_config.h).
#include <string>

namespace meshinv::prior {

// `rings` if it is kCubTemplateRings or kCarTemplateRings; else throws meshinv::Error saying
// "<source> must be 16 (CUB) or 31 (cars), got <rings>" (`source` names the setting in the
// caller's terms, e.g. "option --rings").
int checked_template_rings(int rings, const std::string& source);

}  // namespace meshinv::prior
