#include "core/evaluation/evaluation_report.h"

#include <doctest/doctest.h>

using namespace meshinv::evaluation;
using Json = nlohmann::ordered_json;

TEST_CASE("evaluation report: means and medians over the items that have each metric") {
  auto item = [](const std::string& id, double iou, double chamfer, bool voxels) {
    Json metrics = {
        {"mask_iou_input", iou},
        {"chamfer_l2", chamfer},
        {"fscores",
         {{{"threshold", 0.01}, {"fscore", 0.5}}, {{"threshold", 0.02}, {"fscore", 0.7}}}}};
    metrics["voxel_iou"] = voxels ? Json{{"computed", true}, {"iou", 0.4}}
                                  : Json{{"computed", false}, {"reason", "asset not closed"}};
    return Json{{"id", id},
                {"asset", "car"},
                {"metrics", metrics},
                {"seconds", {{"optimisation", 2.0}, {"total", 3.0}}}};
  };
  const std::vector<Json> items = {item("a", 0.5, 0.01, true), item("b", 0.7, 0.03, false),
                                   item("c", 0.9, 0.02, false)};
  const Json report =
      evaluation_report_json({{"manifest", "m.csv"}}, items, {{"x", "photo: x.png: cannot read"}});
  CHECK(report["manifest"] == "m.csv");
  CHECK(report["summary"]["mask_iou_input"]["mean"].get<double>() == doctest::Approx(0.7));
  CHECK(report["summary"]["chamfer_l2"]["median"].get<double>() == doctest::Approx(0.02));
  CHECK(report["summary"]["voxel_iou"]["count"] == 1);
  CHECK(report["summary"]["fscore@0.02"]["mean"].get<double>() == doctest::Approx(0.7));
  CHECK(report["summary"].contains("novel_view_psnr") == false);
  CHECK(report["seconds_per_item"]["total"]["mean"].get<double>() == doctest::Approx(3.0));
  CHECK(report["skipped"][0]["reason"] == "photo: x.png: cannot read");
  const std::string md = evaluation_report_markdown(report);
  CHECK(md.find("# Evaluation report: GAN inversion") != std::string::npos);
  CHECK(md.find("| mask_iou_input | 0.7 | 0.7 | 3 |") != std::string::npos);
  CHECK(md.find("| b | car | 0.7 |") != std::string::npos);
  CHECK(md.find("| x | photo: x.png: cannot read |") != std::string::npos);
}

TEST_CASE("evaluation report: the title names the no-prior baseline") {
  const Json report = evaluation_report_json({{"method", "no_prior"}, {"model", nullptr}}, {}, {});
  const std::string md = evaluation_report_markdown(report);
  CHECK(md.rfind("# Evaluation report: no-prior baseline\n", 0) == 0);
  CHECK(md.find("- method: `no_prior`") != std::string::npos);
  CHECK(md.find("- model:") == std::string::npos);
}
