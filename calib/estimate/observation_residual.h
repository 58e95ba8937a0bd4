// Per-observation outcome of an adjustment: residual, test statistic and rejection.
//
// residual_px = observed_px - projected_px ("observed minus computed"), in pixels.
#pragma once

#include <string>

#include <Eigen/Core>

namespace boresight {

struct ObservationResidual {
  std::string image_name;
  std::string point_id;
  int source_line = 0;                                    // line in the observations file
  Eigen::Vector2d observed_px = Eigen::Vector2d::Zero();  // as measured
  Eigen::Vector2d residual_px = Eigen::Vector2d::Zero();  // observed - projected
  // Test statistic of the observation (see the producing solver): for the resection the
  // normalised residual w = sqrt(v^T Q_vv^-1 v) of the whitened residual v (a-priori
  // sigma0 = 1, 2 degrees of freedom), for the bundle
  // adjustment the standardised residual |v| / sigma_px.
  double test_statistic = 0.0;
  bool rejected = false;
  std::string reason;  // why it was rejected, empty when used
};

}  // namespace boresight
