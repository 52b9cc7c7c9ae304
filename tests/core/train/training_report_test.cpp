#include "core/train/training_report.h"

#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "geometry/template_sphere.h"
#include "tests/core/train/tiny_training.h"
#include "tests/support/tiny_pseudogt.h"
#include "tests/test_support.h"

using namespace meshinv;
using namespace meshinv::train;

TEST_CASE("the training report names the set as given and this run's sizes and throughput") {
  test::ScratchFolder folder;
  test::write_tiny_pseudogt(folder.file("pgt"), {});
  const PseudoGtDataset set(folder.file("pgt"));
  TrainingConfig config = test::tiny_training_config();
  config.batch_size = 3;
  GanTrainer trainer(config, set, make_template_sphere(16), 5);
  for (int i = 0; i < 3; ++i) trainer.step();

  // A relative name stays relative: reports made from the repository name its folders so.
  const std::string text = training_report_json(trainer, {"data/prior/pgt", set.size(), 5});
  REQUIRE(text.back() == '\n');
  const nlohmann::json report = nlohmann::json::parse(text);
  CHECK(report["configuration"] == "small");
  CHECK(report["pseudogt"] == "data/prior/pgt");
  CHECK(report["items"] == set.size());
  CHECK(report["batch_size"] == 3);
  CHECK(report["seed"] == 5);
  CHECK(report["iteration"] == 3);
  CHECK(report["parameters"]["generator"] == trainer.generator().generator().parameter_count());
  CHECK(report["parameters"]["uv_discriminators"] == trainer.uv_discriminators().parameter_count());
  CHECK(report["parameters"]["patch_discriminator"] ==
        trainer.patch_discriminator().parameter_count());

  const TrainingTimings& t = trainer.timings();
  const nlohmann::json& run = report["this_run"];
  REQUIRE(t.generated_images > 0);
  CHECK(run["generated_images"] == t.generated_images);
  CHECK(run["seconds"].get<double>() == doctest::Approx(t.total()));
  CHECK(run["images_per_second"].get<double>() ==
        doctest::Approx(double(t.generated_images) / t.total()));
  const double images = double(t.generated_images);
  CHECK(run["seconds_per_image"]["render"].get<double>() == doctest::Approx(t.render / images));
  CHECK(run["seconds_per_image"]["optimiser"].get<double>() ==
        doctest::Approx(t.optimiser / images));
  CHECK(run["seconds_per_image"].size() == 10);
}
