#include "core/train/training_report.h"

#include <algorithm>
#include <nlohmann/json.hpp>

namespace meshinv::train {
namespace {

using Json = nlohmann::ordered_json;

Json timings_json(const TrainingTimings& t, const scaleout::Communicator& communicator) {
  const double images = double(std::max<int64_t>(1, t.generated_images));
  Json seconds_per_image = {{"data", t.data / images},
                            {"generator_forward", t.generator_forward / images},
                            {"generator_backward", t.generator_backward / images},
                            {"uv_discriminators_forward", t.uv_forward / images},
                            {"uv_discriminators_backward", t.uv_backward / images},
                            {"render", t.render / images},
                            {"render_backward", t.render_backward / images},
                            {"patch_discriminator_forward", t.patch_forward / images},
                            {"patch_discriminator_backward", t.patch_backward / images},
                            {"optimiser", t.optimiser / images}};
  const auto rate = [&](int64_t count) { return t.total() > 0 ? double(count) / t.total() : 0.0; };
  const scaleout::CommunicationCounters& sums = communicator.counters();
  return {{"ranks", communicator.size()},
          {"generated_images", t.batch_images},
          {"seconds", t.total()},
          {"images_per_second", rate(t.batch_images)},
          {"images_per_second_per_rank", rate(t.generated_images)},
          {"seconds_per_image", seconds_per_image},
          {"communication",
           {{"reductions", sums.reductions}, {"bytes", sums.bytes}, {"seconds", sums.seconds}}}};
}

}  // namespace

std::string training_report_json(GanTrainer& trainer, const TrainingRunFacts& run) {
  const Json report = {{"configuration", trainer.config().name},
                       {"pseudogt", run.pseudogt},
                       {"items", run.items},
                       {"batch_size", trainer.config().batch_size},
                       {"seed", run.seed},
                       {"iteration", trainer.iteration()},
                       {"parameters",
                        {{"generator", trainer.generator().generator().parameter_count()},
                         {"uv_discriminators", trainer.uv_discriminators().parameter_count()},
                         {"patch_discriminator", trainer.patch_discriminator().parameter_count()}}},
                       {"this_run", timings_json(trainer.timings(), trainer.communicator())}};
  return report.dump(2) + "\n";
}

}  // namespace meshinv::train
