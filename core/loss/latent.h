#pragma once
// The latent (negative log-likelihood) loss (method-reference §5.4): L_z = mean_d(z_d² / 2).
#include <Eigen/Core>

namespace meshinv::loss {

struct LatentValue {
  double value = 0;
  Eigen::VectorXf gradient;  // z / D
};

// Throws meshinv::Error for an empty or non-finite code.
LatentValue latent_loss(const Eigen::VectorXf& z);

}  // namespace meshinv::loss
