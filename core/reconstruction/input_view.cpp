#include "core/reconstruction/input_view.h"

#include <cmath>

#include "core/render/renderer.h"
#include "core/render/turntable.h"

namespace meshinv::reconstruction {

InputView render_input_view(const MeshArrays& mesh, const PlanarMap& texture,
                            const inversion::InversionResult& result,
                            const inversion::InversionOptions& options) {
  render::RenderSettings settings;
  settings.width = result.input.image.width;
  settings.height = result.input.image.height;
  settings.soft_silhouette = false;
  settings.threads = options.threads;
  render::Renderer renderer(settings);
  const render::RenderResult& render = renderer.render(
      project(result.camera, mesh.vertices, options.quaternion_mode), mesh, texture);
  InputView view;
  view.picture = render::white_background_picture(render);
  view.mask = render.hard_mask;
  view.fidelity = evaluation::input_view_fidelity(view.picture, view.mask, result.input.image,
                                                  result.input.mask);
  return view;
}

nlohmann::ordered_json input_view_json(
    const std::optional<evaluation::InputViewFidelity>& fidelity) {
  if (!fidelity) {
    return {{"pixels", 0}, {"note", "the render and the photo's mask do not overlap"}};
  }
  const auto rgb = [](const Eigen::Vector3d& c) { return std::vector<double>{c[0], c[1], c[2]}; };
  nlohmann::ordered_json psnr = fidelity->psnr;
  if (std::isinf(fidelity->psnr)) psnr = nullptr;
  return {{"pixels", fidelity->pixels},
          {"psnr", psnr},
          {"ssim", fidelity->ssim},
          {"mean_colour_error", fidelity->colour_error},
          {"render_mean_rgb", rgb(fidelity->render_mean)},
          {"photo_mean_rgb", rgb(fidelity->photo_mean)},
          {"ssim_window", evaluation::kSsimWindow}};
}

}  // namespace meshinv::reconstruction
