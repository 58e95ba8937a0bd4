// Robust loss functions by name, for options structs that hold no Ceres types.
//
// Names: "none" (plain least squares), "huber", "cauchy". The scale is the knee of the loss in
// units of the whitened residual (sigmas).
#pragma once

#include <string>

namespace ceres {
class LossFunction;
}

namespace boresight {

// Throws std::invalid_argument naming `what` when `name` is not a known loss.
void CheckRobustLossName(const std::string& name, const std::string& what);

// A new loss (owned by the caller or by the ceres::Problem), nullptr for "none".
ceres::LossFunction* MakeRobustLoss(const std::string& name, double scale_sigma);

}  // namespace boresight
