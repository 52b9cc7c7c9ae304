#include "core/prior/class_rule.h"

#include "geometry/error.h"

namespace meshinv::prior {

std::optional<std::int64_t> resolve_class(std::int64_t class_count,
                                          std::optional<std::int64_t> requested,
                                          const std::string& source) {
  const std::string range = "[0, " + std::to_string(class_count) + ")";
  if (class_count == 0) {
    if (requested) throw Error("the model is unconditional: " + source + " does not apply");
    return std::nullopt;
  }
  if (class_count == 1) {
    if (requested && *requested != 0) {
      throw Error("the model has one class: " + source + " must be 0 (or left out), got " +
                  std::to_string(*requested));
    }
    return 0;  // nothing to choose
  }
  if (!requested) throw Error("the model is class-conditional: give " + source + " in " + range);
  if (*requested < 0 || *requested >= class_count) {
    throw Error("class " + std::to_string(*requested) + " (" + source + ") is out of range " +
                range);
  }
  return requested;
}

}  // namespace meshinv::prior
