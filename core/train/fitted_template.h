#pragma once
// The template a pseudo-GT set's meshes were fitted on, as `meshinv pseudogt` records it in the
// set's report.json. Training on another template would read every mesh map as a different shape.
#include <optional>
#include <string>

namespace meshinv::train {

// The rings of the set's template; none for a set without a report.json or without the field.
// Throws meshinv::Error naming the report when it is not valid JSON or the field not an integer.
std::optional<int> pseudogt_template_rings(const std::string& pseudogt);

// Throws meshinv::Error naming the set's report.json when the set was fitted on a template other
// than the `rings`-ring one; nothing when `fitted` is none.
void check_template_rings(const std::string& pseudogt, std::optional<int> fitted, int rings);

}  // namespace meshinv::train
