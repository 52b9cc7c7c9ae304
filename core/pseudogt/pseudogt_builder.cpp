#include "core/pseudogt/pseudogt_builder.h"

#include <omp.h>

#include <chrono>
#include <map>
#include <mutex>
#include <optional>

namespace meshinv::pseudogt {
namespace {

using Clock = std::chrono::steady_clock;

// The workers of the calling thread, made on its first item.
Workers& thread_workers(const PseudoGtSettings& s, std::vector<Workers>& workers) {
  Workers& w = workers[size_t(omp_get_thread_num())];
  if (!w.fitter) {
    TextureProjectionOptions projection;
    projection.width = projection.height = s.resolution;
    projection.rows =
        TexelRows::corner_aligned;  // the generator's texture as the renderer samples it
    w.fitter = std::make_unique<MeshFitter>(s.template_mesh, s.fit);
    w.projector = std::make_unique<TextureProjector>(s.template_mesh, projection);
  }
  return w;
}

// Per asset: its work items, in manifest order; assets in order of first appearance.
void group_by_asset(const std::vector<PseudoGtInput>& inputs, const std::vector<size_t>& work,
                    std::vector<AssetFit>& assets, std::vector<std::vector<size_t>>& indices) {
  std::map<std::string, size_t> index_of;
  for (const size_t i : work) {
    const auto [at, added] = index_of.emplace(inputs[i].asset, assets.size());
    if (added) {
      assets.push_back(AssetFit{inputs[i].asset, false, false, nlohmann::json()});
      indices.emplace_back();
    }
    indices[at->second].push_back(i);
  }
}

struct Loop {
  const PseudoGtSettings& s;
  const std::vector<PseudoGtInput>& inputs;
  int threads;
  std::vector<ItemOutcome>& outcomes;
  std::vector<Workers> workers;
  std::function<void(const std::vector<size_t>&)> report;

  void per_view(const std::vector<size_t>& work) {
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
    for (size_t k = 0; k < work.size(); ++k) {
      if (s.cancellation.requested()) continue;
      const size_t i = work[k];
      ItemOutcome& o = outcomes[i];
      try {
        if (std::optional<ItemOutcome> finished = finished_outcome(s, inputs[i])) {
          o = *finished;
        } else {
          o = process_view(s, inputs[i], thread_workers(s, workers));
        }
      } catch (const std::exception& error) {
        o = ItemOutcome();
        o.reason = error.what();
      }
      report({i});
    }
  }

  void per_asset(std::vector<AssetFit>& assets, const std::vector<std::vector<size_t>>& items) {
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
    for (size_t a = 0; a < assets.size(); ++a) {
      if (s.cancellation.requested()) continue;
      const std::vector<size_t>& indices = items[a];
      try {
        if (!resume_asset(s, inputs, indices, outcomes, assets[a])) {
          process_asset(s, inputs, indices, outcomes, assets[a], thread_workers(s, workers));
        }
      } catch (const std::exception& error) {
        for (const size_t i : indices) {
          if (outcomes[i].ok || !outcomes[i].reason.empty()) continue;
          outcomes[i] = ItemOutcome();
          outcomes[i].reason = error.what();
        }
      }
      report(indices);
    }
  }
};

}  // namespace

PseudoGtBuild build_pseudogt_items(const PseudoGtSettings& s,
                                   const std::vector<PseudoGtInput>& inputs, int threads,
                                   const FinishedItems& finished) {
  PseudoGtBuild build;
  build.outcomes.resize(inputs.size());
  std::vector<size_t> work, refused;
  for (size_t i = 0; i < inputs.size(); ++i) {
    build.outcomes[i].reason = refusal(inputs[i], s.shape_fit);
    (build.outcomes[i].reason.empty() ? work : refused).push_back(i);
  }
  build.attempted = work.size();
  std::vector<std::vector<size_t>> asset_items;
  if (s.shape_fit == ShapeFit::per_asset) group_by_asset(inputs, work, build.assets, asset_items);

  std::mutex mutex;
  const auto report = [&](const std::vector<size_t>& indices) {
    const std::lock_guard<std::mutex> lock(mutex);
    finished(indices, build.outcomes);
  };
  report(refused);
  const auto start = Clock::now();
  Loop loop{s, inputs, threads, build.outcomes, std::vector<Workers>(size_t(threads)), report};
  if (s.shape_fit == ShapeFit::per_view) {
    loop.per_view(work);
  } else {
    loop.per_asset(build.assets, asset_items);
  }
  s.cancellation.throw_if_requested();
  build.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return build;
}

}  // namespace meshinv::pseudogt
