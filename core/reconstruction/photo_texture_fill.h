#pragma once
// Texel-grid helpers of the photo texture (photo_texture.h), in the renderer's texture layout:
// columns wrap around (u is circular, bilinear.h), rows end at the poles.
#include <vector>

#include "geometry/planar_map.h"

namespace meshinv::reconstruction {

// Per texel of a width × height grid (row-major): the distance in texels (3-4 chamfer metric,
// within 7 % of Euclidean) to the nearest texel where `inside` is 0, capped at `cap`; 0 where
// `inside` is 0. Columns wrap around; the first and last rows have no neighbour beyond them.
std::vector<float> distance_to_outside(const std::vector<unsigned char>& inside, int width,
                                       int height, float cap);

// Gives every texel where `known` is 0 the mean of its known 8-neighbours, growing the known
// region ring by ring until every texel is known (columns wrap), so that bilinear lookups and
// mip-maps next to the UV atlas's uncovered texels never see black. Leaves `texture` as it is
// when no texel is known.
void dilate_into_unknown(PlanarMap& texture, std::vector<unsigned char> known);

}  // namespace meshinv::reconstruction
