#include "calib/estimate/robust_loss.h"

#include <stdexcept>

#include <ceres/loss_function.h>

namespace boresight {

void CheckRobustLossName(const std::string& name, const std::string& what) {
  if (name != "none" && name != "huber" && name != "cauchy") {
    throw std::invalid_argument(what + ": '" + name + "' is not one of none, huber, cauchy");
  }
}

ceres::LossFunction* MakeRobustLoss(const std::string& name, double scale_sigma) {
  CheckRobustLossName(name, "robust loss");
  if (name == "huber") return new ceres::HuberLoss(scale_sigma);
  if (name == "cauchy") return new ceres::CauchyLoss(scale_sigma);
  return nullptr;
}

}  // namespace boresight
