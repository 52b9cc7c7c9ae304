#include "core/loss/latent.h"

#include "geometry/error.h"

namespace meshinv::loss {

LatentValue latent_loss(const Eigen::VectorXf& z) {
  if (z.size() == 0) throw Error("latent loss: the latent code is empty");
  if (!z.allFinite()) throw Error("latent loss: the latent code has a non-finite entry");
  const double d = double(z.size());
  LatentValue r;
  r.value = z.cast<double>().squaredNorm() / (2 * d);
  r.gradient = (z.cast<double>() / d).cast<float>();
  return r;
}

}  // namespace meshinv::loss
