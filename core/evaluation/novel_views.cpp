#include "core/evaluation/novel_views.h"

#include <algorithm>

#include "core/dataset/dataset_view.h"
#include "core/inversion/inverter.h"
#include "core/render/renderer.h"
#include "core/render/turntable.h"
#include "geometry/error.h"
#include "geometry/metrics/masked_psnr.h"
#include "geometry/metrics/masked_ssim.h"

namespace meshinv::evaluation {

NovelViewComparison compare_novel_views(const MeshArrays& reconstruction,
                                        const PlanarMap& reconstruction_texture,
                                        const MeshArrays& reference,
                                        const PlanarMap& reference_texture,
                                        const Eigen::Vector3f& centre,
                                        const NovelViewOptions& options) {
  render::RenderSettings settings;
  settings.width = settings.height = options.size;
  settings.soft_silhouette = false;
  settings.threads = options.threads;
  render::Renderer renderer(settings);
  const MeshArrays two_sided_reference = dataset::two_sided(reference);
  MatrixX3fR reconstruction_vertices = reconstruction.vertices;
  reconstruction_vertices.rowwise() -= centre.transpose();
  MatrixX3fR reference_vertices = two_sided_reference.vertices;
  reference_vertices.rowwise() -= centre.transpose();

  NovelViewComparison result;
  for (const render::TurntableView& view : render::turntable_views(options.views)) {
    const render::RenderResult& a = renderer.render(project(view.camera, reconstruction_vertices),
                                                    reconstruction, reconstruction_texture);
    const Image a_picture = render::white_background_picture(a), a_mask = a.hard_mask;
    const render::RenderResult& b = renderer.render(project(view.camera, reference_vertices),
                                                    two_sided_reference, reference_texture);
    const Image b_picture = render::white_background_picture(b);
    Image united = a_mask;
    bool any = false;
    for (size_t p = 0; p < united.pixels.size(); ++p) {
      united.pixels[p] = std::max(united.pixels[p], b.hard_mask.pixels[p]);
      any = any || united.pixels[p] > 0.5f;
    }
    if (!any) {
      throw Error("novel view at azimuth " + std::to_string(view.azimuth_degrees) +
                  "° shows neither mesh");
    }
    ViewComparison comparison;
    comparison.azimuth_degrees = view.azimuth_degrees;
    comparison.psnr = metrics::masked_psnr(a_picture, b_picture, united);
    comparison.ssim = metrics::masked_ssim(a_picture, b_picture, united);
    comparison.mask_iou = inversion::mask_iou(a_mask, b.hard_mask);
    result.psnr += comparison.psnr / double(options.views);
    result.ssim += comparison.ssim / double(options.views);
    result.mask_iou += comparison.mask_iou / double(options.views);
    result.views.push_back(comparison);
    result.reconstruction_pictures.push_back(a_picture);
    result.reference_pictures.push_back(b_picture);
  }
  return result;
}

}  // namespace meshinv::evaluation
