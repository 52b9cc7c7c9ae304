#pragma once
// The postprocess report as a few lines for people (meshinv postprocess prints them; the JSON of
// postprocess_report_json() is for programs).
#include <string>

#include "geometry/postprocess/postprocess.h"

namespace meshinv::postprocess {

// Three lines, each ending in '\n': the output mesh's size and topology, its checks, and what
// the weld changed. The report's warnings are not part of it.
std::string postprocess_summary(const PostprocessReport& report);

}  // namespace meshinv::postprocess
