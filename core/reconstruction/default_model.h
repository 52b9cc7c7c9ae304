#pragma once
// The bundled prior that reconstruction uses when no model file is given: the file named by the
// environment variable MESHINV_MODEL, else the installed <prefix>/share/meshinv/models/ copy, else
// the source tree's samples/models/ one (a build run in place).
#include <string>
#include <vector>

namespace meshinv::reconstruction {

inline constexpr char kModelEnvironmentVariable[] = "MESHINV_MODEL";
inline constexpr char kBundledModelName[] = "cars_small.safetensors";

// Where the default is looked for, in order (MESHINV_MODEL only when set).
std::vector<std::string> default_model_candidates();

// The first candidate that exists. Throws meshinv::Error listing the places looked at when none
// does, and naming the file when MESHINV_MODEL is set to one that does not exist.
std::string default_model_path();

}  // namespace meshinv::reconstruction
