#pragma once
// A tiny pseudo-GT set made the way §7 of the method reference makes one, with our own pieces
// instead of a reconstruction network: the template deformed by a random generator's mesh map,
// textured with a real photo (chicken.jpg) resized to the texture size, rendered by the renderer
// under a random camera (the "photo", its hard mask the "mask"), and the visibility taken from
// the renderer's own texture gradient (texels that reach a pixel), so that the RGBA texture
// holds the photo's colour exactly where the photo sees the surface.
#include <string>

namespace meshinv::test {

struct TinyPseudoGtOptions {
  int items = 4;
  int texture_resolution = 64;
  int photo_size = 64;
  int rings = 16;
  int class_count = 1;  // classes 0..count−1 in turn
  unsigned seed = 7;
};

// Writes FOLDER/manifest.csv and the item files; the last row is a skipped one (the reader
// must ignore it).
void write_tiny_pseudogt(const std::string& folder, const TinyPseudoGtOptions& options);

}  // namespace meshinv::test
