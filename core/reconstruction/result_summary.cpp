#include "core/reconstruction/result_summary.h"

#include <cstdarg>
#include <cstdio>

namespace meshinv::reconstruction {
namespace {

__attribute__((format(printf, 1, 2))) std::string format(const char* pattern, ...) {
  char text[256];
  va_list values;
  va_start(values, pattern);
  std::vsnprintf(text, sizeof text, pattern, values);
  va_end(values);
  return text;
}

// "texture: photo 512² (seen 32 %, mirrored 25 %, generated 43 % of the covered texels)".
std::string texture_line(const TextureSummary& t) {
  std::string line = format("texture: %s %dx%d", texture_source_name(t.written), t.size, t.size);
  if (t.written == TextureSource::photo) {
    line += format(" (seen %.0f %%, mirrored %.0f %%, generated %.0f %% of the covered texels)",
                   100 * t.seen, 100 * t.mirrored, 100 * t.generated);
  }
  return line;
}

}  // namespace

std::vector<std::string> reconstruction_summary(const JobOutcome& outcome,
                                                const std::string& folder) {
  const inversion::InversionResult& r = outcome.result;
  const postprocess::MeshChecks& m = outcome.written.mesh_checks.output;
  const inversion::LossTerms& loss = r.final_losses;
  std::vector<std::string> lines = {
      format("mask IoU %.4f (render vs the pre-processed mask)", r.mask_iou) +
          (r.refinement ? format("; %.4f before the shape refinement (%d iterations)",
                                 r.refinement->mask_iou_before, r.refinement->iterations)
                        : std::string()),
      format("final loss %.5g: Chamfer mask %.5g, Chamfer texture %.5g, latent %.5g", loss.total,
             loss.chamfer_mask, loss.chamfer_texture_pixel, loss.latent),
      std::string("camera ") + (r.camera_estimate ? "estimated from the mask" : "given") +
          format(": scale %.4f, translation (%.4f, %.4f)", r.camera.scale, r.camera.tx,
                 r.camera.ty),
      format("z: best of %d candidates", r.init_samples) +
          (r.class_index >= 0 ? format(", class %lld", static_cast<long long>(r.class_index))
                              : std::string()),
      format("time %.1f s, %s generator products (camera %.1f s, z candidates %.1f s, "
             "optimisation %.1f s",
             r.timings.total, nn::precision_name(r.precision).c_str(), r.timings.camera,
             r.timings.initialisation, r.timings.optimisation) +
          (r.refinement ? format(", refinement %.1f s)", r.timings.refinement) : std::string(")")),
      format("mesh: %d vertices, %d faces", m.vertices, m.faces) +
          (m.closed ? ", closed" : ", not closed") +
          (m.two_manifold ? ", 2-manifold" : ", not 2-manifold") +
          (m.self_intersecting ? format(", %d self-intersections", m.self_intersections)
                               : ", no self-intersection"),
      texture_line(outcome.written.texture_summary),
      "files in " + folder + " (report.json, turntable.png, overlay.png, loss.svg, mesh.obj)",
  };
  for (const std::string& warning : outcome.warnings) lines.push_back("warning: " + warning);
  return lines;
}

std::vector<std::string> projection_summary(const PhotoProjection& projection, int texture_size,
                                            const std::string& path) {
  const ProjectedTexture& projected = projection.texture;
  const MaskOrigin& mask = projection.mask;
  std::vector<std::string> lines = {
      format("visible fraction %.4f: %d of the %d texels inside the UV atlas take the photo's "
             "colour (%d seen, the rest outside the mask)",
             projected.visible_fraction(), projected.filled_texels, projected.covered_texels,
             projected.visible_texels),
      format("texture %dx%d RGBA (alpha 255 = seen): ", texture_size, texture_size) + path,
  };
  if (mask.source == MaskSource::segmented) {
    lines.push_back(format("mask: segmented (%.1f %% of the photo, %d piece(s)) by ",
                           100.0 * mask.object_fraction, mask.components) +
                    mask.segmenter);
  } else {
    lines.push_back(std::string("mask: ") +
                    (mask.source == MaskSource::alpha ? "the photo's alpha" : "given"));
  }
  for (const std::string& warning : mask.warnings) lines.push_back("warning: mask: " + warning);
  return lines;
}

}  // namespace meshinv::reconstruction
