#pragma once
// The resumable evaluation of a dataset split (`meshinv evaluate`, docs/evaluation.md): which
// manifest rows this run does (split, limit, shard, and the resume rule: a row is done when its
// items/<id>/item.json exists), the loop over them (a bad row is that row's failure, whatever
// went wrong, and the run goes on: finding F1), and the report over every done row of the
// selection, from this run, earlier runs or other shards.
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/dataset/dataset_manifest.h"
#include "core/dataset/split.h"
#include "core/evaluation/evaluation_header.h"
#include "core/evaluation/evaluation_report.h"
#include "core/evaluation/item_evaluation.h"
#include "geometry/image.h"

namespace meshinv::evaluation {

// The rows of `split` in manifest order, the first `limit` of them (0: all).
std::vector<dataset::DatasetRow> select_rows(const std::vector<dataset::DatasetRow>& rows,
                                             dataset::Split split, int limit);

// The indices into `rows` this run evaluates: those k the shard owns whose status is ok and
// that have no items_folder/<id>/item.json yet.
std::vector<size_t> rows_to_evaluate(const std::vector<dataset::DatasetRow>& rows,
                                     scaleout::Shard shard, const std::string& items_folder);

struct RunOutcome {
  int evaluated = 0;
  std::map<std::string, std::string> failures;  // row id -> reason
};

// Called after each row with the row and its record, or with its failure (record null).
using ItemCallback =
    std::function<void(const dataset::DatasetRow& row, const nlohmann::ordered_json* record,
                       const std::string* failure)>;

// Evaluates rows[k] for each k of `todo` into items_folder/<id>/ (item_evaluation.h). Any
// exception of a row, not only meshinv::Error, is recorded as its failure; Cancelled (from
// settings.cancellation) stops the run.
RunOutcome evaluate_rows(reconstruction::ReconstructionMethod& method,
                         const std::vector<dataset::DatasetRow>& rows,
                         const std::vector<size_t>& todo, const std::string& root,
                         const std::string& items_folder, ItemSettings& settings,
                         const ItemCallback& on_item = {});

// What the report covers: every done row's record (and its grid row, up to `grid_items`), the
// rows skipped in the manifest or failed in this run, and the rows still pending.
struct DoneRows {
  std::vector<nlohmann::ordered_json> records;
  std::vector<SkippedItem> skipped;
  std::vector<Image> grid;
  int pending = 0;
};

DoneRows collect_done_rows(const std::vector<dataset::DatasetRow>& rows,
                           const std::string& items_folder,
                           const std::map<std::string, std::string>& failures, int grid_items);

// Writes report.json, report.md and (with grid rows) grid.png into `output`, together.
void write_evaluation_report(const std::string& output, const nlohmann::ordered_json& report,
                             const std::vector<Image>& grid);

// The report of a run over `rows` (the selection) after this run's `outcome`, written into
// `output` (items in output/items): every done row, the FID over them (fid_report.h), the header.
// A sharded run writes its shard record instead (evaluation_shards.h), without the FID.
struct RunReport {
  DoneRows done;
  nlohmann::ordered_json fid;
};
RunReport report_evaluation(const reconstruction::ReconstructionMethod& method,
                            const std::vector<dataset::DatasetRow>& rows,
                            const RunSelection& selection, const ItemSettings& settings,
                            const RunOutcome& outcome, double seconds, const std::string& output,
                            int grid_items);

}  // namespace meshinv::evaluation
