#pragma once
// Which class a model runs with, decided once for every front end (reconstruct, the MeshLab
// facade, evaluate, the inverter): a class-conditional model (class_count > 1) needs a class in
// [0, class_count); a model with exactly one class uses it (none given: 0; a given class must be
// 0); an unconditional model (class_count 0) takes none.
#include <cstdint>
#include <optional>
#include <string>

namespace meshinv::prior {

// The class to run a model of `class_count` classes with (none: unconditional). `source` names
// where the class comes from in the caller's terms (e.g. "--class", "the list's class column"),
// so that the meshinv::Error thrown for a missing, out-of-range or inapplicable class says what
// to change.
std::optional<std::int64_t> resolve_class(std::int64_t class_count,
                                          std::optional<std::int64_t> requested,
                                          const std::string& source);

}  // namespace meshinv::prior
