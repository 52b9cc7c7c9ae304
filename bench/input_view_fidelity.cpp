// The input-view fidelity of a written reconstruction (issue 19's must-show; not a CI test): the
// output folder's mesh.obj with its mesh.png, rendered with camera.json (the crop camera) at the
// inversion size, against the pre-processed photo (prepare_photo), inside both masks (the
// render's and the photo's): PSNR, SSIM and the mean-colour error (the largest channel's
// difference of the mean colours, RGB in [0, 1]), and the PSNR without a 2-pixel silhouette band.
// One line per folder, then the means.
// With --pictures, writes FOLDER/input_view.png: the render, the photo and 4 × their difference
// inside both masks.
// Usage: input_view_fidelity [--size=256] [--pictures] FOLDER PHOTO MASK [FOLDER PHOTO MASK ...]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "core/inversion/prepare_photo.h"
#include "core/render/renderer.h"
#include "geometry/camera_json.h"
#include "geometry/contact_sheet.h"
#include "geometry/error.h"
#include "geometry/image_io.h"
#include "geometry/mesh_io.h"
#include "geometry/metrics/masked_psnr.h"
#include "geometry/metrics/masked_ssim.h"
#include "geometry/texture_image.h"

using namespace meshinv;

namespace {

struct Fidelity {
  double psnr = 0, ssim = 0, colour_error = 0;
  double interior_psnr = 0;  // inside both masks eroded by kBorder pixels: without the silhouette
};

constexpr int kBorder = 2;

// `mask` (one channel, 0/1) eroded by `radius` pixels (a square neighbourhood).
Image eroded(const Image& mask, int radius) {
  Image out(mask.width, mask.height, 1);
  for (int y = 0; y < mask.height; ++y) {
    for (int x = 0; x < mask.width; ++x) {
      float inside = 1;
      for (int dy = -radius; dy <= radius; ++dy) {
        for (int dx = -radius; dx <= radius; ++dx) {
          const int u = x + dx, v = y + dy;
          if (u < 0 || v < 0 || u >= mask.width || v >= mask.height || mask.at(u, v, 0) < 0.5f) {
            inside = 0;
          }
        }
      }
      out.at(x, y, 0) = inside;
    }
  }
  return out;
}

Fidelity input_view(const std::string& folder, const std::string& photo, const std::string& mask,
                    int size, bool pictures) {
  const MeshFile file = read_mesh(folder + "/mesh.obj");
  const MeshArrays mesh = extract_mesh_arrays(file.mesh);
  const PlanarMap texture = texture_from_image(read_image(folder + "/mesh.png"));
  const WeakPerspectiveCamera<float> camera = read_camera_json(folder + "/camera.json");
  const PhotoAndMask input = read_photo_and_mask(photo, mask);
  const inversion::PreparedPhoto prepared = inversion::prepare_photo(input.photo, input.mask, size);
  render::RenderSettings settings;
  settings.width = settings.height = size;
  settings.soft_silhouette = false;
  render::Renderer renderer(settings);
  const render::RenderResult& r = renderer.render(project(camera, mesh.vertices), mesh, texture);
  Image picture(size, size, 3), both(size, size, 1);
  double render_mean[3] = {0, 0, 0}, photo_mean[3] = {0, 0, 0}, count = 0;
  for (size_t i = 0; i < both.pixels.size(); ++i) {
    both.pixels[i] = r.hard_mask.pixels[i] * prepared.mask.pixels[i];
    for (int c = 0; c < 3; ++c) {
      picture.pixels[3 * i + c] = image_value(r.image.pixels[3 * i + c]);
      render_mean[c] += both.pixels[i] * picture.pixels[3 * i + c];
      photo_mean[c] += both.pixels[i] * prepared.image.pixels[3 * i + c];
    }
    count += both.pixels[i];
  }
  if (pictures) {
    Image difference(size, size, 3);
    for (size_t i = 0; i < difference.pixels.size(); ++i) {
      difference.pixels[i] = std::min(
          1.0f, 4 * both.pixels[i / 3] * std::abs(picture.pixels[i] - prepared.image.pixels[i]));
    }
    write_image(folder + "/input_view.png",
                contact_sheet({picture, prepared.image, difference}, 3));
  }
  Fidelity f;
  f.psnr = metrics::masked_psnr(picture, prepared.image, both);
  f.ssim = metrics::masked_ssim(picture, prepared.image, both);
  f.interior_psnr = metrics::masked_psnr(picture, prepared.image, eroded(both, kBorder));
  for (int c = 0; c < 3; ++c) {
    f.colour_error = std::max(f.colour_error, std::abs(render_mean[c] - photo_mean[c]) / count);
  }
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  int size = inversion::kInversionImageSize;
  bool pictures = false;
  std::vector<std::string> args;
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "--size=", 7) == 0) {
      size = std::atoi(argv[i] + 7);
    } else if (std::strcmp(argv[i], "--pictures") == 0) {
      pictures = true;
    } else {
      args.emplace_back(argv[i]);
    }
  }
  if (args.empty() || args.size() % 3 != 0) {
    std::fprintf(stderr,
                 "usage: input_view_fidelity [--size=256] [--pictures] FOLDER PHOTO MASK [...]\n");
    return 2;
  }
  Fidelity sum;
  const size_t items = args.size() / 3;
  try {
    for (size_t i = 0; i < items; ++i) {
      const Fidelity f = input_view(args[3 * i], args[3 * i + 1], args[3 * i + 2], size, pictures);
      std::printf("%s\tpsnr %.2f\tssim %.4f\tmean-colour error %.4f\tinterior psnr %.2f\n",
                  args[3 * i].c_str(), f.psnr, f.ssim, f.colour_error, f.interior_psnr);
      sum.psnr += f.psnr, sum.ssim += f.ssim, sum.colour_error += f.colour_error;
      sum.interior_psnr += f.interior_psnr;
    }
  } catch (const Error& error) {
    std::fprintf(stderr, "input_view_fidelity: %s\n", error.what());
    return 1;
  }
  std::printf("mean of %zu\tpsnr %.2f\tssim %.4f\tmean-colour error %.4f\tinterior psnr %.2f\n",
              items, sum.psnr / items, sum.ssim / items, sum.colour_error / items,
              sum.interior_psnr / items);
  return 0;
}
