#pragma once
// The report of a whole `meshinv reconstruct --batch` list: `OUT/batch_report.json` and a table
// of it, `OUT/batch_report.md`. Built from the list's rows, the shard records at hand
// (shard_record.h) and each finished item's report.json, by one function for both writers: an
// unsharded run at its end, and `meshinv reconstruct join` for the shards of a Slurm array (which
// never write it themselves: they would race on it).
//
// An item is done when its folder holds a finished reconstruction (whichever run wrote it),
// failed when a shard record says so, else pending (its shard has not reported, or was stopped).
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/reconstruction/batch_list.h"
#include "core/reconstruction/shard_record.h"

namespace meshinv::reconstruction {

// `list`: as the runs were given it. `rows`: read_batch_list(list, output). `records`: of shards
// 0..shard_count-1, any missing (the "missing" shards of the summary). Per item: index, row,
// photo, output (its folder, relative to `output`), status, reason (failed), and from its
// report.json mask_source, mask_iou, input_view (pixels, psnr, ssim, mean_colour_error) and
// seconds (its timings_seconds.total); then a summary (counts, the mean mask IoU of the done
// items, the sum of their seconds) and the shards (count, reported, missing, and as "runs" each
// record's host, counts and wall seconds). Throws meshinv::Error naming an item's report.json that
// is not JSON.
nlohmann::ordered_json batch_report_json(const std::string& list, const std::vector<BatchRow>& rows,
                                         const std::filesystem::path& output,
                                         const std::vector<ShardRecord>& records, int shard_count);

// The report as markdown: the summary, then a table of one line per item.
std::string batch_report_markdown(const nlohmann::ordered_json& report);

// Writes batch_report.json and batch_report.md into `output`, together (atomic_output.h), and
// returns the path of batch_report.json.
std::filesystem::path write_batch_report(const std::filesystem::path& output,
                                         const nlohmann::ordered_json& report);

}  // namespace meshinv::reconstruction
