#pragma once
// One dataset picture: an asset rendered with Lambert shading from a camera, over a background,
// and its silhouette.
#include "core/render/renderer.h"
#include "geometry/camera.h"

namespace meshinv::dataset {

// `mesh` with every face twice, once per winding: real assets are often not consistently
// oriented (or are open surfaces seen from both sides), and the renderer culls back faces. The
// twin of a face always faces the other way, so exactly the visible surface remains.
MeshArrays two_sided(const MeshArrays& mesh);

struct ViewImages {
  Image photo;  // RGB: the shaded render where the mask is set, the background elsewhere
  Image mask;   // 1 channel, 1 where a face covers the pixel centre (the renderer's hard mask)
  int covered_pixels = 0;
};

// Settings of a renderer for dataset pictures: `size`² pixels, Lambert shading towards the [0, 1]
// textures' black, no soft silhouette, one thread (the pictures run in parallel instead).
render::RenderSettings dataset_render_settings(int size);

// `renderer` has the settings above; `texture` holds colours in [0, 1]; `background` is RGB of
// the renderer's size.
ViewImages render_dataset_view(render::Renderer& renderer, const MeshArrays& mesh,
                               const PlanarMap& texture, const WeakPerspectiveCamera<float>& camera,
                               const Image& background);

// Texture map (C×H×W) with the image's values in [0, 1], RGB.
PlanarMap unit_texture(const Image& image);

}  // namespace meshinv::dataset
