#pragma once
// The files of the latent sensitivity study (`meshinv evaluate sensitivity`, Appendix C;
// latent_sensitivity.h): sensitivity.json (options, fits, every point), sensitivity.md (the fit
// table), and the log-log scatter panels with their fitted lines as sensitivity.svg and .png.
#include <string>

#include "core/evaluation/latent_sensitivity.h"

namespace meshinv::evaluation {

// The markdown summary (also what the command prints).
std::string sensitivity_markdown(const SensitivityStudy& study, const SensitivityOptions& options,
                                 const std::string& model_path);

// Writes the four files into `output` (created if needed), together. `model_path` is named and
// hashed in sensitivity.json. Returns the markdown. Throws meshinv::Error naming a file that
// cannot be written.
std::string write_sensitivity_report(const std::string& output, const SensitivityStudy& study,
                                     const SensitivityOptions& options,
                                     const std::string& model_path);

}  // namespace meshinv::evaluation
