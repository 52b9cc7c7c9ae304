#pragma once
// Two finished evaluations side by side (`meshinv evaluate compare`, docs/evaluation.md): on the
// items both have (matched by id), each summary metric's mean and median per evaluation,
// recomputed over those common items only, and on how many of them each one is the better; as
// markdown (the prior-vs-baseline table of docs/results.md).
#include <nlohmann/json.hpp>
#include <string>

namespace meshinv::evaluation {

// One evaluation: its report.json value and the label its columns get.
struct LabelledReport {
  std::string label;
  nlohmann::ordered_json report;

  // The report.json of the evaluation folder `folder`, labelled with the folder. Throws
  // meshinv::Error naming the file when it is missing (not an evaluation) or unreadable.
  static LabelledReport of_folder(const std::string& folder);
};

// Throws meshinv::Error when the two have no item in common or their F-score thresholds differ
// (the same column would then hold different metrics).
std::string evaluation_comparison_markdown(const LabelledReport& first,
                                           const LabelledReport& second);

}  // namespace meshinv::evaluation
