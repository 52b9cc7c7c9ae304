#include "core/pseudogt/shape_fits.h"

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <fstream>
#include <optional>

#include "geometry/atomic_output.h"
#include "geometry/elapsed.h"
#include "geometry/error.h"

namespace meshinv::pseudogt {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using Clock = std::chrono::steady_clock;

// Lists every item's status in the asset's record and writes it (after the asset's items).
void write_asset_record(const PseudoGtSettings& s, const std::vector<PseudoGtInput>& inputs,
                        const std::vector<size_t>& indices,
                        const std::vector<ItemOutcome>& outcomes, Json record, AssetFit& fit) {
  Json listed = Json::array();
  for (const size_t i : indices) {
    Json entry = {{"id", inputs[i].id}, {"status", outcomes[i].ok ? "ok" : "skipped"}};
    if (!outcomes[i].ok) entry["reason"] = outcomes[i].reason;
    listed.push_back(entry);
  }
  record["items"] = listed;
  fs::create_directories(asset_record_path(s, fit.asset).parent_path());
  StagedOutput staged;
  {
    const std::string path = asset_record_path(s, fit.asset).string();
    std::ofstream out(staged.stage(path));
    out << record.dump(2) << "\n";
    if (!out) throw file_error(path, "cannot write");
  }
  staged.commit();
  fit.record = record;
  fit.done = true;
}

// Whether the fit of `views` ends finite (`fit` then holds it).
bool finite_fit(MeshFitter& fitter, const std::vector<FitView>& views, MeshFit& fit) {
  try {
    fit = fitter.fit(views);
  } catch (const Error&) {
    return false;  // the Chamfer term refuses non-finite positions
  }
  return fit.vertices.allFinite();
}

}  // namespace

MeshFit fit_shared_mesh(MeshFitter& fitter, const std::vector<FitView>& views,
                        std::vector<size_t>& dropped) {
  MeshFit shared;
  if (finite_fit(fitter, views, shared)) return shared;
  std::vector<FitView> kept;
  for (size_t k = 0; k < views.size(); ++k) {
    MeshFit alone;
    if (finite_fit(fitter, {views[k]}, alone)) {
      kept.push_back(views[k]);
    } else {
      dropped.push_back(k);
    }
  }
  if (dropped.empty() || kept.empty() || !finite_fit(fitter, kept, shared)) {
    dropped.clear();
    throw Error("the shared mesh fit of the asset's views is not finite");
  }
  return shared;
}

ItemOutcome process_view(const PseudoGtSettings& s, const PseudoGtInput& input, Workers& w) {
  const auto start = Clock::now();
  const ViewInput view = read_view(input);
  const MeshFit fit = w.fitter->fit({prepare_fit_view(*w.fitter, input, view)});
  ItemShape shape{&fit.vertices, &fit.mesh_map, fit.mask_iou,
                  fit.losses.empty() ? 0.0 : fit.losses.back(), seconds_since(start)};
  return write_item(s, input, view, shape, w);
}

bool resume_asset(const PseudoGtSettings& s, const std::vector<PseudoGtInput>& inputs,
                  const std::vector<size_t>& indices, std::vector<ItemOutcome>& outcomes,
                  AssetFit& fit) {
  std::ifstream in(asset_record_path(s, fit.asset));
  if (!in) return false;
  try {
    const Json record = Json::parse(in);
    if (record.at("resolution").get<int>() != s.resolution) return false;
    const Json& listed = record.at("items");
    if (listed.size() != indices.size()) return false;
    std::vector<ItemOutcome> resumed;
    for (size_t k = 0; k < indices.size(); ++k) {
      const PseudoGtInput& input = inputs[indices[k]];
      const Json& entry = listed.at(k);
      if (entry.at("id").get<std::string>() != input.id) return false;
      if (entry.at("status").get<std::string>() == "ok") {
        std::optional<ItemOutcome> finished = finished_outcome(s, input);
        if (!finished) return false;
        resumed.push_back(*finished);
      } else {
        ItemOutcome o;
        o.resumed = true;
        o.reason = entry.at("reason").get<std::string>();
        resumed.push_back(o);
      }
    }
    for (size_t k = 0; k < indices.size(); ++k) outcomes[indices[k]] = resumed[k];
    fit.record = record;
    fit.done = fit.resumed = true;
    return true;
  } catch (const std::exception&) {
    return false;  // a damaged record: redo the asset
  }
}

void process_asset(const PseudoGtSettings& s, const std::vector<PseudoGtInput>& inputs,
                   const std::vector<size_t>& indices, std::vector<ItemOutcome>& outcomes,
                   AssetFit& fit, Workers& w) {
  const auto start = Clock::now();
  std::vector<FitView> views;
  std::vector<size_t> fitted;  // indices of the items behind `views`
  for (const size_t i : indices) {
    try {
      const ViewInput input = read_view(inputs[i]);
      views.push_back(prepare_fit_view(*w.fitter, inputs[i], input));
      fitted.push_back(i);
    } catch (const std::exception& error) {
      outcomes[i].reason = error.what();
    }
  }
  std::optional<MeshFit> fitted_mesh;
  if (!views.empty()) {
    std::vector<size_t> dropped;
    fitted_mesh = fit_shared_mesh(*w.fitter, views, dropped);
    for (auto k = dropped.rbegin(); k != dropped.rend(); ++k) {
      const size_t i = fitted[*k];
      outcomes[i].reason = file_error(inputs[i].camera,
                                      "the mesh fit is not finite with this view; the asset was "
                                      "fitted without it")
                               .what();
      views.erase(views.begin() + std::ptrdiff_t(*k));
      fitted.erase(fitted.begin() + std::ptrdiff_t(*k));
    }
  }
  Json record = {{"asset", fit.asset},
                 {"resolution", s.resolution},
                 {"shape_fit", shape_fit_name(s.shape_fit)},
                 {"views", views.size()}};
  if (fitted_mesh) {
    const MeshFit& shared = *fitted_mesh;
    const double fit_seconds = seconds_since(start);
    const double final_loss = shared.losses.empty() ? 0.0 : shared.losses.back();
    for (size_t k = 0; k < fitted.size(); ++k) {
      const size_t i = fitted[k];
      try {
        const ItemShape shape{&shared.vertices, &shared.mesh_map, shared.view_mask_ious[k],
                              final_loss, fit_seconds / double(fitted.size())};
        outcomes[i] = write_item(s, inputs[i], read_view(inputs[i]), shape, w);
      } catch (const std::exception& error) {
        outcomes[i] = ItemOutcome();
        outcomes[i].reason = error.what();
      }
    }
    const auto [lo, hi] =
        std::minmax_element(shared.view_mask_ious.begin(), shared.view_mask_ious.end());
    record["fit_iou"] = {{"mean", shared.mask_iou}, {"min", *lo}, {"max", *hi}};
    record["final_fit_loss"] = final_loss;
    record["seconds"] = {{"fit", fit_seconds}, {"total", seconds_since(start)}};
  }
  write_asset_record(s, inputs, indices, outcomes, record, fit);
}

}  // namespace meshinv::pseudogt
