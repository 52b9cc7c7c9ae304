#include "core/pseudogt/pseudogt_item.h"

#include <chrono>
#include <fstream>
#include <vector>

#include "core/pseudogt/asset_shapes.h"
#include "core/pseudogt/gradient_visibility.h"
#include "core/pseudogt/mesh_map_file.h"
#include "core/pseudogt/visibility_agreement.h"
#include "geometry/atomic_output.h"
#include "geometry/camera_json.h"
#include "geometry/contact_sheet.h"
#include "geometry/elapsed.h"
#include "geometry/error.h"

namespace meshinv::pseudogt {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using Clock = std::chrono::steady_clock;

constexpr int kSheetCell = 160;  // pixels per preview picture

// Nearest-neighbour picture of `image` at size × size with its RGB (alpha composited over a grey
// checkerboard, so that empty texels read as empty).
Image sheet_picture(const Image& image, int size) {
  Image out(size, size, 3);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const int sx = std::min(image.width - 1, x * image.width / size);
      const int sy = std::min(image.height - 1, y * image.height / size);
      const float a = image.channels == 4 ? image.at(sx, sy, 3) : 1.0f;
      const float checker = ((x / 8 + y / 8) % 2) ? 0.75f : 0.6f;
      for (int c = 0; c < 3; ++c) {
        const float v = image.at(sx, sy, image.channels >= 3 ? c : 0);
        out.at(x, y, c) = a * v + (1 - a) * checker;
      }
    }
  }
  return out;
}

// The reference's gradient visibility (1024² render) against the Embree one.
Json visibility_agreement(const PseudoGtSettings& s, const ProjectedTexture& texture,
                          const MatrixX3fR& vertices, const WeakPerspectiveCamera<float>& camera,
                          const TextureProjector& projector) {
  const MatrixX3fR ndc = project(camera, vertices);
  const std::vector<unsigned char> gradient = gradient_visibility(
      ndc, projector.mesh(), s.resolution, s.resolution, GradientVisibilityOptions());
  const VisibilityAgreement a =
      compare_visibility(texture.visible, gradient, projector.atlas(), projector.mesh(), ndc);
  return {{"agreement", a.agreement()},
          {"agreement_beyond_footprint", a.agreement_beyond_footprint()},
          {"covered", a.covered},
          {"both", a.both},
          {"neither", a.neither},
          {"embree_only", a.embree_only},
          {"gradient_only", a.gradient_only},
          {"footprint", a.footprint},
          {"silhouette", a.silhouette},
          {"other", a.other}};
}

// The item's pictures and mesh map, staged in `folder`.
void stage_item_files(StagedOutput& staged, const fs::path& folder, const ViewInput& view,
                      const ItemShape& shape, const ProjectedTexture& texture,
                      const TextureProjector& projector) {
  const PhotoAndMask& pm = view.photo;
  write_image(staged.stage((folder / "texture.png").string()), texture.texture);
  write_mesh_map(staged.stage((folder / "mesh_map.npy").string()), *shape.mesh_map);
  write_camera_json(staged.stage((folder / "camera.json").string()), view.camera);
  write_image(staged.stage((folder / "photo.png").string()), pm.photo);
  Image mask(pm.mask.width, pm.mask.height, 1);
  for (size_t p = 0; p < mask.pixels.size(); ++p) {
    mask.pixels[p] = pm.mask.pixels[p] > kMaskThreshold ? 1.0f : 0.0f;
  }
  write_image(staged.stage((folder / "mask.png").string()), mask);
  const std::vector<Image> preview = {
      sheet_picture(pm.photo, kSheetCell),
      sheet_picture(shaded_mesh_picture(projector.mesh(), *shape.vertices, view.camera, kSheetCell),
                    kSheetCell),
      sheet_picture(texture.texture, kSheetCell)};
  write_image(staged.stage((folder / "preview.png").string()), contact_sheet(preview, 3, 2));
}

}  // namespace

ViewInput read_view(const PseudoGtInput& input) {
  if (input.photo.empty()) throw Error("the row has no photo");
  if (input.camera.empty()) throw Error("the row has no camera");
  ViewInput view{
      read_photo_and_mask(
          input.photo, input.mask.empty() ? std::nullopt : std::optional<std::string>(input.mask)),
      read_camera_json(input.camera)};
  if (view.photo.photo.width != view.photo.photo.height) {
    throw file_error(input.photo, "is " + std::to_string(view.photo.photo.width) + "×" +
                                      std::to_string(view.photo.photo.height) +
                                      ": the mesh fit needs square photos");
  }
  return view;
}

FitView prepare_fit_view(const MeshFitter& fitter, const PseudoGtInput& input,
                         const ViewInput& view) {
  try {
    return fitter.prepare_view(view.photo.mask, view.camera);
  } catch (const RefusedView& refused) {
    const bool mask = refused.cause == RefusedView::Cause::mask;
    throw file_error(mask ? (input.mask.empty() ? input.photo : input.mask) : input.camera,
                     refused.what());
  }
}

ItemOutcome write_item(const PseudoGtSettings& s, const PseudoGtInput& input, const ViewInput& view,
                       const ItemShape& shape, Workers& w) {
  const auto start = Clock::now();
  ItemOutcome o;
  o.fit_seconds = shape.fit_seconds;
  const ProjectedTexture texture =
      w.projector->project(*shape.vertices, view.camera, view.photo.photo, view.photo.mask);
  o.projection_seconds = seconds_since(start);
  if (texture.filled_texels == 0) throw Error("no texel of the fitted mesh sees the photo");
  o.fit_iou = shape.fit_iou;
  o.visible_fraction = texture.visible_fraction();
  if (s.compare_visibility) {
    o.agreement = visibility_agreement(s, texture, *shape.vertices, view.camera, *w.projector);
  }

  const fs::path folder = item_folder(s, input);
  fs::create_directories(folder);
  StagedOutput staged;
  stage_item_files(staged, folder, view, shape, texture, *w.projector);
  o.total_seconds = o.fit_seconds + seconds_since(start);
  o.ok = true;
  Json record = {
      {"id", input.id},
      {"resolution", s.resolution},
      {"shape_fit", shape_fit_name(s.shape_fit)},
      {"fit_iou", o.fit_iou},
      {"visible_fraction", o.visible_fraction},
      {"filled_texels", texture.filled_texels},
      {"visible_texels", texture.visible_texels},
      {"covered_texels", texture.covered_texels},
      {"final_fit_loss", shape.final_fit_loss},
      {"seconds",
       {{"fit", o.fit_seconds}, {"projection", o.projection_seconds}, {"total", o.total_seconds}}}};
  if (!o.agreement.is_null()) record["visibility_agreement"] = o.agreement;
  // item.json last: its presence marks the item finished for a rerun.
  {
    std::ofstream out(staged.stage((folder / "item.json").string()));
    out << record.dump(2) << "\n";
    if (!out) throw file_error((folder / "item.json").string(), "cannot write");
  }
  staged.commit();
  return o;
}

std::optional<ItemOutcome> finished_outcome(const PseudoGtSettings& s, const PseudoGtInput& input) {
  const fs::path folder = item_folder(s, input);
  std::ifstream in(folder / "item.json");
  if (!in) return std::nullopt;
  try {
    const Json j = Json::parse(in);
    for (const char* f :
         {"texture.png", "mesh_map.npy", "camera.json", "photo.png", "mask.png", "preview.png"}) {
      if (!fs::exists(folder / f)) return std::nullopt;
    }
    if (j.at("resolution").get<int>() != s.resolution) return std::nullopt;
    if (j.value("shape_fit", std::string("per-view")) != shape_fit_name(s.shape_fit)) {
      return std::nullopt;
    }
    ItemOutcome o;
    o.ok = o.resumed = true;
    o.fit_iou = j.at("fit_iou").get<double>();
    o.visible_fraction = j.at("visible_fraction").get<double>();
    o.fit_seconds = j.at("seconds").at("fit").get<double>();
    o.projection_seconds = j.at("seconds").at("projection").get<double>();
    o.total_seconds = j.at("seconds").at("total").get<double>();
    if (j.contains("visibility_agreement")) o.agreement = j.at("visibility_agreement");
    return o;
  } catch (const std::exception&) {
    return std::nullopt;  // a damaged record: redo the item
  }
}

}  // namespace meshinv::pseudogt
