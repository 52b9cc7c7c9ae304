#include "core/pseudogt/pseudogt_summary.h"

#include <fstream>
#include <map>

#include "core/pseudogt/pseudogt_set.h"
#include "geometry/atomic_output.h"
#include "geometry/contact_sheet.h"
#include "geometry/error.h"

namespace meshinv::pseudogt {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

constexpr int kShapeCell = 96;  // pixels per view on shapes.png

void stage_manifest(StagedOutput& staged, const fs::path& folder,
                    const std::vector<PseudoGtInput>& inputs,
                    const std::vector<ItemOutcome>& outcomes) {
  std::vector<PseudoGtRow> rows;
  for (size_t i = 0; i < inputs.size(); ++i) {
    const PseudoGtInput& input = inputs[i];
    const ItemOutcome& o = outcomes[i];
    rows.push_back(
        o.ok ? finished_row(input.id, input.asset, input.class_index, o.fit_iou, o.visible_fraction)
             : skipped_row(input.id, input.asset, input.class_index, o.reason));
  }
  const std::string path = (folder / "manifest.csv").string();
  write_pseudogt_manifest(staged.stage(path), path, rows);
}

// Per item figures, and the summary's counts and sums.
struct ItemFigures {
  Json items = Json::array();
  double iou_sum = 0, visible_sum = 0, item_seconds = 0;
  int ok = 0, skipped = 0, computed = 0, resumed = 0;
  std::vector<size_t> ok_items;
};

ItemFigures item_figures(const std::vector<PseudoGtInput>& inputs,
                         const std::vector<ItemOutcome>& outcomes) {
  ItemFigures f;
  for (size_t i = 0; i < inputs.size(); ++i) {
    const ItemOutcome& o = outcomes[i];
    Json j = {{"id", inputs[i].id}, {"status", o.ok ? "ok" : "skipped"}};
    if (!o.ok) {
      j["reason"] = o.reason;
      ++f.skipped;
    } else {
      j["fit_iou"] = o.fit_iou;
      j["visible_fraction"] = o.visible_fraction;
      j["resumed"] = o.resumed;
      j["seconds"] = {
          {"fit", o.fit_seconds}, {"projection", o.projection_seconds}, {"total", o.total_seconds}};
      if (!o.agreement.is_null()) j["visibility_agreement"] = o.agreement;
      f.iou_sum += o.fit_iou;
      f.visible_sum += o.visible_fraction;
      if (o.resumed) {
        ++f.resumed;
      } else {
        ++f.computed;
        f.item_seconds += o.total_seconds;
      }
      ++f.ok;
      f.ok_items.push_back(i);
    }
    f.items.push_back(j);
  }
  return f;
}

Json report_json(const PseudoGtSettings& s, const SummaryOptions& options, const ItemFigures& f,
                 double wall) {
  const int ok = f.ok;
  return {{"manifest", options.manifest},
          {"split", dataset::split_name(options.split)},
          {"resolution", s.resolution},
          {"template_rings", options.template_rings},
          {"fit",
           {{"iterations", s.fit.iterations},
            {"fit_size", s.fit.fit_size},
            {"learning_rate", s.fit.learning_rate},
            {"chamfer_mask_weight", s.fit.chamfer_mask_weight},
            {"silhouette_weight", s.fit.silhouette_weight},
            {"smoothness_weight", s.fit.smoothness_weight},
            {"shape_fit", shape_fit_name(s.shape_fit)},
            {"views_per_step", s.fit.views_per_step},
            {"seed", s.fit.seed}}},
          {"threads", options.threads},
          {"summary",
           {{"items", f.items.size()},
            {"ok", ok},
            {"skipped", f.skipped},
            {"resumed", f.resumed},
            {"computed", f.computed},
            {"mean_fit_iou", ok ? f.iou_sum / ok : 0.0},
            {"mean_visible_fraction", ok ? f.visible_sum / ok : 0.0},
            {"seconds_per_computed_item", f.computed ? f.item_seconds / f.computed : 0.0},
            {"wall_seconds", wall},
            {"items_per_second", f.computed && wall > 0 ? f.computed / wall : 0.0}}},
          {"items", f.items}};
}

// The ok items' meshes and textures per asset against its gt_mesh; shapes.png staged.
std::vector<AssetShapeMetrics> stage_shapes(StagedOutput& staged, const PseudoGtSettings& s,
                                            const std::vector<PseudoGtInput>& inputs,
                                            const std::vector<ItemOutcome>& outcomes, int threads) {
  std::vector<AssetShapes> assets;
  std::map<std::string, size_t> index_of;
  for (size_t i = 0; i < inputs.size(); ++i) {
    if (!outcomes[i].ok) continue;
    const auto [at, added] = index_of.emplace(inputs[i].asset, assets.size());
    if (added) assets.push_back(AssetShapes{inputs[i].asset, inputs[i].gt_mesh, {}, {}});
    assets[at->second].mesh_maps.push_back((item_folder(s, inputs[i]) / "mesh_map.npy").string());
    assets[at->second].textures.push_back((item_folder(s, inputs[i]) / "texture.png").string());
  }
  std::vector<AssetShapeMetrics> shapes = compare_asset_shapes(
      s.template_mesh, assets, metrics::SurfaceComparisonOptions(), kShapeCell, threads);
  std::vector<Image> rows;
  for (const AssetShapeMetrics& m : shapes) {
    if (m.picture.width > 0) rows.push_back(m.picture);
  }
  // One row per asset: gt_mesh | first item's mesh | last item's mesh, three views each.
  if (!rows.empty()) {
    write_image(staged.stage((s.output / "shapes.png").string()), contact_sheet(rows, 1, 6));
  }
  return shapes;
}

// Items evenly spread over the set, so that the sheet shows many assets; one row per item:
// photo | fitted mesh | partial texture.
void stage_contact_sheet(StagedOutput& staged, const PseudoGtSettings& s,
                         const std::vector<PseudoGtInput>& inputs,
                         const std::vector<size_t>& ok_items, int sheet_items) {
  std::vector<Image> sheet;
  const size_t sheet_count = std::min(ok_items.size(), size_t(sheet_items));
  for (size_t k = 0; k < sheet_count; ++k) {
    const PseudoGtInput& input = inputs[ok_items[k * ok_items.size() / sheet_count]];
    sheet.push_back(read_image((item_folder(s, input) / "preview.png").string()));
  }
  if (!sheet.empty()) {
    write_image(staged.stage((s.output / "contact_sheet.png").string()),
                contact_sheet(sheet, 1, 6));
  }
}

// What the join needs of a shard's run besides the report's settings.
Json shard_json(const scaleout::Shard& shard, const SummaryOptions& options) {
  return {{"index", shard.index},
          {"count", shard.count},
          {"dataset_manifest", fs::absolute(options.manifest).lexically_normal().string()},
          {"shape_metrics", options.shape_metrics},
          {"sheet_items", options.sheet_items}};
}

}  // namespace

PseudoGtSummary write_pseudogt_summary(const PseudoGtSettings& s,
                                       const std::vector<PseudoGtInput>& inputs,
                                       const PseudoGtBuild& build, const SummaryOptions& options) {
  const fs::path folder =
      options.shard ? s.output / shard_record_folder(options.shard->index, options.shard->count)
                    : s.output;
  fs::create_directories(folder);
  StagedOutput staged;
  stage_manifest(staged, folder, inputs, build.outcomes);
  const ItemFigures figures = item_figures(inputs, build.outcomes);
  Json report = report_json(s, options, figures, build.wall_seconds);
  if (options.shard) report["shard"] = shard_json(*options.shard, options);
  if (s.shape_fit == ShapeFit::per_asset) {
    Json assets = Json::array();
    for (const AssetFit& fit : build.assets) {
      Json j = fit.record;
      j["resumed"] = fit.resumed;
      j.erase("items");
      assets.push_back(j);
    }
    report["assets"] = assets;
  }
  PseudoGtSummary summary;
  if (options.shape_metrics && !options.shard) {
    summary.shapes = stage_shapes(staged, s, inputs, build.outcomes, options.threads);
    report["shapes"] = asset_shapes_json(summary.shapes);
    const Json& mean = report["shapes"]["mean_over_assets"];
    summary.shape_assets = mean["assets"].get<int>();
    summary.mean_chamfer_l2 = mean["chamfer_l2"].get<double>();
  }
  {
    std::ofstream out(staged.stage((folder / "report.json").string()));
    out << report.dump(2) << "\n";
    if (!out) throw file_error((folder / "report.json").string(), "cannot write");
  }
  if (!options.shard) stage_contact_sheet(staged, s, inputs, figures.ok_items, options.sheet_items);
  staged.commit();
  summary.ok = figures.ok;
  summary.skipped = figures.skipped;
  summary.resumed = figures.resumed;
  summary.computed = figures.computed;
  summary.mean_fit_iou = figures.ok ? figures.iou_sum / figures.ok : 0.0;
  return summary;
}

}  // namespace meshinv::pseudogt
