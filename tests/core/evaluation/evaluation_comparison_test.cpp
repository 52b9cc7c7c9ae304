#include "core/evaluation/evaluation_comparison.h"

#include <doctest/doctest.h>

#include "geometry/error.h"

using namespace meshinv::evaluation;
using Json = nlohmann::ordered_json;

namespace {

Json item(const std::string& id, double iou, double chamfer, double threshold = 0.02) {
  return Json{
      {"id", id},
      {"metrics",
       {{"mask_iou_input", iou},
        {"chamfer_l2", chamfer},
        {"fscores",
         {{{"threshold", 0.01}, {"fscore", 0.5}}, {{"threshold", threshold}, {"fscore", 0.7}}}}}}};
}

}  // namespace

TEST_CASE("evaluation comparison: statistics over the common items, wins by direction") {
  const LabelledReport prior{
      "eval/prior",
      {{"method", "gan_inversion"},
       {"model", {{"path", "cars_small.safetensors"}}},
       {"items", {item("a", 0.9, 0.01), item("b", 0.8, 0.05), item("only_prior", 0.1, 9.0)}}}};
  const LabelledReport baseline{
      "eval/np",
      {{"method", "no_prior"},
       {"model", nullptr},
       {"items", {item("b", 0.6, 0.02), item("a", 0.7, 0.03), item("only_np", 0.0, 1.0)}}}};
  const std::string md = evaluation_comparison_markdown(prior, baseline);
  CHECK(md.find("- A: `eval/prior`: method `gan_inversion`, model `cars_small.safetensors`") !=
        std::string::npos);
  CHECK(md.find("- B: `eval/np`: method `no_prior`\n") != std::string::npos);
  CHECK(md.find("items in common: 2 (A has 3, B has 3)") != std::string::npos);
  // IoU: A (0.9, 0.8) beats B (0.7, 0.6) on both; Chamfer (lower better): A wins a, B wins b.
  CHECK(md.find("| mask_iou_input | 0.85 | 0.65 | 0.85 | 0.65 | 2 | 2 | 0 |") != std::string::npos);
  CHECK(md.find("| chamfer_l2 ↓ | 0.03 | 0.025 | 0.03 | 0.025 | 2 | 1 | 1 |") != std::string::npos);
  CHECK(md.find("| fscore@0.02 | 0.7 | 0.7 | 0.7 | 0.7 | 2 | 0 | 0 |") != std::string::npos);
  CHECK(md.find("voxel_iou") == std::string::npos);  // neither has it
  CHECK(md.find("- options that differ (A vs B): none\n") != std::string::npos);
}

TEST_CASE("evaluation comparison: an ablation pair names the option it switches") {
  Json a_item = item("a", 0.9, 0.01), b_item = item("a", 0.8, 0.02);
  a_item["metrics"]["input_view"] = {{"psnr", 21.5}, {"mean_colour_error", 0.05}};
  b_item["metrics"]["input_view"] = {{"psnr", 12.0}, {"mean_colour_error", 0.25}};
  const Json options = {{"seed", 1}, {"loss_weights", {{"chamfer_texture_pixel", 1.0}}}};
  Json switched = options;
  switched["loss_weights"]["chamfer_texture_pixel"] = 0.0;
  switched["texture"] = "generated";
  const LabelledReport on{"eval/on", {{"options", options}, {"items", {a_item}}}};
  const LabelledReport off{"eval/off", {{"options", switched}, {"items", {b_item}}}};
  const std::string md = evaluation_comparison_markdown(on, off);
  CHECK(md.find("- options that differ (A vs B): `loss_weights/chamfer_texture_pixel` 1.0 vs "
                "0.0; `texture` – vs \"generated\"\n") != std::string::npos);
  CHECK(md.find("| input_view_psnr | 21.5 | 12 | 21.5 | 12 | 1 | 1 | 0 |") != std::string::npos);
  CHECK(md.find("| input_view_colour_error ↓ | 0.05 | 0.25 | 0.05 | 0.25 | 1 | 1 | 0 |") !=
        std::string::npos);
}

TEST_CASE("evaluation comparison: refuses disjoint items and different thresholds") {
  const LabelledReport a{"A", {{"items", {item("a", 0.9, 0.01)}}}};
  const LabelledReport other_items{"B", {{"items", {item("z", 0.9, 0.01)}}}};
  CHECK_THROWS_WITH_AS(evaluation_comparison_markdown(a, other_items),
                       doctest::Contains("no item in common"), meshinv::Error);
  const LabelledReport other_threshold{"B", {{"items", {item("a", 0.9, 0.01, 0.05)}}}};
  CHECK_THROWS_WITH_AS(evaluation_comparison_markdown(a, other_threshold),
                       doctest::Contains("fscore@0.02 vs fscore@0.05"), meshinv::Error);
}
