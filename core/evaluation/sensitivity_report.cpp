#include "core/evaluation/sensitivity_report.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <utility>
#include <vector>

#include "core/evaluation/log_log_plot.h"
#include "core/reconstruction/file_hash.h"
#include "geometry/atomic_output.h"
#include "geometry/image_io.h"

namespace meshinv::evaluation {

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

// Titles and colours in kSensitivityLosses order.
const std::vector<std::pair<std::string, std::string>>& loss_titles() {
  static const std::vector<std::pair<std::string, std::string>> titles = {
      {"Chamfer mask", "#1f77b4"},
      {"1 - soft IoU", "#d62728"},
      {"soft L1", "#2ca02c"},
      {"1 - hard IoU", "#9467bd"},
      {"hard L1", "#ff7f0e"}};
  return titles;
}

Json sensitivity_json(const SensitivityStudy& study, const SensitivityOptions& options,
                      const std::string& model_path) {
  Json json;
  json["model"] = {{"path", model_path}, {"hash", reconstruction::file_hash(model_path)}};
  json["options"] = {{"samples", options.samples},
                     {"etas", study.etas},
                     {"seed", options.seed},
                     {"size", options.size},
                     {"surface_samples", options.surface_samples}};
  Json fits = Json::array();
  for (const LossFit& f : study.fits) {
    fits.push_back({{"loss", f.loss},
                    {"slope", f.slope},
                    {"intercept", f.intercept},
                    {"r_squared", f.r_squared},
                    {"points", f.points},
                    {"dropped", f.dropped}});
  }
  json["fits"] = fits;
  json["seconds"] = study.seconds;
  Json points = Json::array();
  for (const SensitivityPoint& p : study.points) {
    points.push_back({p.sample, p.eta, p.chamfer_3d, p.chamfer_mask, p.soft_iou, p.soft_l1,
                      p.hard_iou, p.hard_l1});
  }
  json["points_columns"] = {"sample",   "eta",     "chamfer_3d", "chamfer_mask",
                            "soft_iou", "soft_l1", "hard_iou",   "hard_l1"};
  json["points"] = points;
  return json;
}

// One panel per loss: its points against the 3D Chamfer, with the fitted line.
std::vector<ScatterSeries> sensitivity_series(const SensitivityStudy& study) {
  std::vector<ScatterSeries> series;
  for (size_t l = 0; l < loss_titles().size(); ++l) {
    ScatterSeries s{loss_titles()[l].first, loss_titles()[l].second, {}, std::nullopt};
    for (const SensitivityPoint& p : study.points) {
      s.points.emplace_back(p.chamfer_3d, sensitivity_loss(p, l));
    }
    if (study.fits[l].points >= 2) s.line = {study.fits[l].slope, study.fits[l].intercept};
    series.push_back(s);
  }
  return series;
}

}  // namespace

std::string sensitivity_markdown(const SensitivityStudy& study, const SensitivityOptions& options,
                                 const std::string& model_path) {
  std::ostringstream md;
  md << "# Sensitivity of the mask losses to the 3D error (Appendix C)\n\n"
     << "Model `" << model_path << "`, " << options.samples << " codes, " << study.etas.size()
     << " jitter sizes η in [" << study.etas.front() << ", " << study.etas.back() << "], "
     << study.seconds << " s.\n\n"
     << "| loss | slope of log abs(ΔL) vs log Chamfer-3D | R² | points | dropped (ΔL = 0) |\n"
     << "|---|---|---|---|---|\n";
  for (size_t l = 0; l < loss_titles().size(); ++l) {
    const LossFit& f = study.fits[l];
    md << "| " << loss_titles()[l].first << " | " << f.slope << " | " << f.r_squared << " | "
       << f.points << " | " << f.dropped << " |\n";
  }
  return md.str();
}

std::string write_sensitivity_report(const std::string& output, const SensitivityStudy& study,
                                     const SensitivityOptions& options,
                                     const std::string& model_path) {
  const Json json = sensitivity_json(study, options, model_path);
  const std::string md = sensitivity_markdown(study, options, model_path);
  const std::vector<ScatterSeries> series = sensitivity_series(study);
  const fs::path folder(output);
  fs::create_directories(folder);
  StagedOutput files;
  std::ofstream(files.stage((folder / "sensitivity.json").string())) << json.dump(1) << "\n";
  std::ofstream(files.stage((folder / "sensitivity.md").string())) << md;
  std::ofstream(files.stage((folder / "sensitivity.svg").string()))
      << log_log_panels_svg(series, "3D Chamfer-L2 (jittered vs original)");
  write_image(files.stage((folder / "sensitivity.png").string()), log_log_panels_image(series));
  files.commit();
  return md;
}

}  // namespace meshinv::evaluation
