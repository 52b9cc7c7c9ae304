#pragma once
// One render as files (meshinv render --camera): the RGBA picture and, if asked, the masks.
#include <optional>
#include <string>

#include "core/render/renderer.h"
#include "geometry/image.h"

namespace meshinv::render {

// RGBA picture of a render: colour x/2 + 1/2, alpha = hard mask.
Image rgba_picture(const RenderResult& result);

struct RenderFiles {
  std::string picture;                   // rgba_picture()
  std::optional<std::string> hard_mask;  // the hard mask, 0 or 1
  std::optional<std::string> soft_mask;  // the soft silhouette (the settings must have computed it)
};

// Writes the files `files` names: every one appears, or none does.
void write_render_files(const RenderResult& result, const RenderFiles& files);

}  // namespace meshinv::render
