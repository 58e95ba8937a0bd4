#include "calib/imu/filter_rts.h"

#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>

namespace boresight {

template <int N>
void SmoothEpochsInPlace(std::vector<FilterEpoch<N>>* epochs,
                         const AttitudeFilterOptions& options) {
  using Matrix = Eigen::Matrix<double, N, N>;
  std::vector<FilterEpoch<N>>& e = *epochs;
  for (std::size_t k = e.size() - 1; k-- > 0;) {
    FilterEpoch<N>& current = e[k];
    const FilterEpoch<N>& next = e[k + 1];
    const Matrix phi = next.transition.template Dense<N>();
    const Matrix phi_p = phi.lazyProduct(current.covariance);
    const Matrix predicted =
        phi_p.lazyProduct(phi.transpose()) + EpochProcessNoise<N>(next.transition.dt_s, options);
    const Eigen::LLT<Matrix> llt(predicted);
    if (llt.info() != Eigen::Success) {
      throw std::runtime_error("attitude smoother: predicted covariance of epoch " +
                               std::to_string(k + 1) + " is not positive definite");
    }
    const Matrix gain = llt.solve(phi_p).transpose();  // C = P Phi^T P_pred^-1
    const Eigen::Matrix<double, N, 1> delta = gain * ErrorBetween<N>(next.posterior, next.prior);
    current.posterior = InjectError<N>(current.posterior, delta);
    const Matrix gain_d = gain.lazyProduct(next.covariance - predicted);
    current.covariance += gain_d.lazyProduct(gain.transpose());
    current.covariance = 0.5 * (current.covariance + current.covariance.transpose()).eval();
  }
}

template void SmoothEpochsInPlace<kAttitudeStateSize>(std::vector<FilterEpoch<kAttitudeStateSize>>*,
                                                      const AttitudeFilterOptions&);
template void SmoothEpochsInPlace<kNavigationStateSize>(
    std::vector<FilterEpoch<kNavigationStateSize>>*, const AttitudeFilterOptions&);

}  // namespace boresight
