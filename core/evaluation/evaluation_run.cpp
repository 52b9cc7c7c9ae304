#include "core/evaluation/evaluation_run.h"

#include <filesystem>
#include <fstream>
#include <optional>

#include "core/evaluation/evaluation_shards.h"
#include "core/evaluation/fid_report.h"
#include "core/evaluation/item_record.h"
#include "geometry/atomic_output.h"
#include "geometry/cancellation.h"
#include "geometry/contact_sheet.h"
#include "geometry/error.h"
#include "geometry/image_io.h"

namespace meshinv::evaluation {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

std::vector<dataset::DatasetRow> select_rows(const std::vector<dataset::DatasetRow>& rows,
                                             dataset::Split split, int limit) {
  std::vector<dataset::DatasetRow> selected;
  for (const dataset::DatasetRow& row : rows) {
    if (dataset::in_split(split, row.split)) selected.push_back(row);
    if (limit > 0 && int(selected.size()) == limit) break;
  }
  return selected;
}

std::vector<size_t> rows_to_evaluate(const std::vector<dataset::DatasetRow>& rows,
                                     scaleout::Shard shard, const std::string& items_folder) {
  std::vector<size_t> todo;
  for (size_t k = size_t(shard.index); k < rows.size(); k += size_t(shard.count)) {
    if (rows[k].status == "ok" &&
        !fs::exists(fs::path(items_folder) / rows[k].id / kItemRecordFile)) {
      todo.push_back(k);
    }
  }
  return todo;
}

RunOutcome evaluate_rows(reconstruction::ReconstructionMethod& method,
                         const std::vector<dataset::DatasetRow>& rows,
                         const std::vector<size_t>& todo, const std::string& root,
                         const std::string& items_folder, ItemSettings& settings,
                         const ItemCallback& on_item) {
  const MeshArrays template_arrays = extract_mesh_arrays(method.template_mesh());
  RunOutcome outcome;
  for (const size_t k : todo) {
    const dataset::DatasetRow& row = rows[k];
    settings.cancellation.throw_if_requested();
    std::string failure;
    try {
      const Json record = evaluate_item(method, template_arrays, row, root,
                                        (fs::path(items_folder) / row.id).string(), settings);
      ++outcome.evaluated;
      if (on_item) on_item(row, &record, nullptr);
      continue;
    } catch (const Cancelled&) {
      throw;  // the whole run stops, not this row
    } catch (const Error& error) {
      failure = error.what();
    } catch (const std::bad_alloc&) {
      failure = "out of memory (std::bad_alloc) evaluating the photo " + row.photo;
    } catch (const std::exception& error) {
      failure = row.photo + ": " + error.what();
    }
    outcome.failures[row.id] = failure;
    if (on_item) on_item(row, nullptr, &failure);
  }
  return outcome;
}

DoneRows collect_done_rows(const std::vector<dataset::DatasetRow>& rows,
                           const std::string& items_folder,
                           const std::map<std::string, std::string>& failures, int grid_items) {
  DoneRows done;
  for (const dataset::DatasetRow& row : rows) {
    const fs::path folder = fs::path(items_folder) / row.id;
    if (row.status != "ok") {
      done.skipped.push_back({row.id, row.reason.empty() ? "skipped in the manifest" : row.reason});
    } else if (fs::exists(folder / kItemRecordFile)) {
      done.records.push_back(read_json_object((folder / kItemRecordFile).string()));
      if (int(done.grid.size()) < grid_items && fs::exists(folder / "grid_row.png")) {
        done.grid.push_back(read_image((folder / "grid_row.png").string()));
      }
    } else if (const auto failed = failures.find(row.id); failed != failures.end()) {
      done.skipped.push_back({row.id, failed->second});
    } else {
      ++done.pending;
    }
  }
  return done;
}

void write_evaluation_report(const std::string& output, const Json& report,
                             const std::vector<Image>& grid) {
  const fs::path folder(output);
  StagedOutput files;
  std::ofstream(files.stage((folder / "report.json").string())) << report.dump(2) << "\n";
  std::ofstream(files.stage((folder / "report.md").string())) << evaluation_report_markdown(report);
  if (!grid.empty())
    write_image(files.stage((folder / "grid.png").string()), contact_sheet(grid, 1));
  files.commit();
}

RunReport report_evaluation(const reconstruction::ReconstructionMethod& method,
                            const std::vector<dataset::DatasetRow>& rows,
                            const RunSelection& selection, const ItemSettings& settings,
                            const RunOutcome& outcome, double seconds, const std::string& output,
                            int grid_items) {
  const std::string items_folder = (std::filesystem::path(output) / "items").string();
  RunReport report;
  report.done = collect_done_rows(rows, items_folder, outcome.failures, grid_items);
  const bool sharded = !selection.shard.whole();
  const std::optional<FidWeights> fid =
      settings.fid ? std::optional<FidWeights>(settings.fid->weights()) : std::nullopt;
  report.fid = sharded ? Json{{"computed", false},
                              {"note",
                               "FID of a sharded run: computed by `meshinv evaluate "
                               "join` over every shard's items"}}
                       : fid_report(fid ? &*fid : nullptr, report.done.records, items_folder);
  const Json header = evaluation_header(
      method, selection, settings, report.fid,
      {rows.size(), report.done.pending, outcome.evaluated, outcome.failures.size(), seconds});
  if (sharded) {
    write_shard_record(output, selection, header, outcome, fid ? &*fid : nullptr);
  } else {
    write_evaluation_report(
        output, evaluation_report_json(header, report.done.records, report.done.skipped),
        report.done.grid);
  }
  return report;
}

}  // namespace meshinv::evaluation
