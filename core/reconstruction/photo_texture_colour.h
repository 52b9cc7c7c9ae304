#pragma once
// The colour transfer that makes the generator's texture match the photo where both are known
// (photo_texture.h): per-channel mean and standard-deviation matching in RGB (Reinhard et al.,
// "Color Transfer between Images", 2001, without their decorrelated colour space). Chosen over a
// least-squares affine fit because the generated and the photo texels are not the same surface
// detail (the generator's texture is only roughly aligned with the photo): a regression then
// shrinks towards the mean colour and flattens the generator's detail, while moment matching
// keeps its contrast and moves its colour.
#include <Eigen/Core>
#include <vector>

namespace meshinv::reconstruction {

// The gain is kept in [1/kMaxColourGain, kMaxColourGain] so that a flat generated texture is not
// blown up into noise (the bundled prior's car textures are dark and low in contrast: on the
// README's photo the unclamped gains were 3.7, over 4 and 2.1, which turned its pole pattern and
// faint stripes into loud ones).
inline constexpr float kMaxColourGain = 2.0f;

// target ≈ gain ⊙ source + offset, per channel.
struct ColourTransfer {
  Eigen::Array3f gain = Eigen::Array3f::Ones(), offset = Eigen::Array3f::Zero();
  Eigen::Array3f apply(const Eigen::Array3f& colour) const { return gain * colour + offset; }
};

// The transfer that gives the `source` colours the weighted mean and standard deviation of the
// `target` colours (the same texels, in the same order; `weights` ≥ 0, one per texel). The identity
// when the weights sum to 0.
ColourTransfer match_colour_statistics(const std::vector<Eigen::Array3f>& source,
                                       const std::vector<Eigen::Array3f>& target,
                                       const std::vector<float>& weights);

}  // namespace meshinv::reconstruction
