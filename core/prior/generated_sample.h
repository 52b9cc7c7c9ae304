#pragma once
// One sample of the generator as meshinv generate writes it: the template deformed by the mesh
// map, the texture, and the code that made them.
#include <cstdint>
#include <string>
#include <vector>

#include "core/nn/tensor.h"
#include "core/prior/generator.h"
#include "geometry/mesh.h"

namespace meshinv::prior {

struct GeneratedSample {
  Mesh mesh;               // the template sphere with the decoded vertices
  GeneratorOutput output;  // 1 × 3 × M × M mesh map and 1 × 3 × T × T texture
  nn::Tensor z;            // 1 × latent_dim
};

// The generator's sample for `z` (and `classes`) on the template of `template_rings` rings.
// Finite weights can still overflow inside the network (fc weights of 3e38): a non-finite output
// is no sample, so it throws meshinv::Error naming `model_path` and `code` (the code's origin in
// the user's terms) rather than being returned.
GeneratedSample generate_sample(Generator& generator, const nn::Tensor& z,
                                const std::vector<int64_t>& classes, int template_rings,
                                const std::string& model_path, const std::string& code);

// sample.obj/.mtl/.png, mesh_map.npy and z.npy in the folder `output` (made if missing, removed
// again if it was made and the writing fails): all of them or none.
void write_generated_sample(const std::string& output, const GeneratedSample& sample);

}  // namespace meshinv::prior
