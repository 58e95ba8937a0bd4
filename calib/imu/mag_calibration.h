// Magnetometer hard- and soft-iron calibration by an ellipsoid fit to the raw samples of the log.
//
// Frames and units: `imu`; magnetic field in gauss (as MagSample).
// Model: calibrated = soft_iron * (raw - offset), with offset the hard-iron vector and soft_iron
// a symmetric positive definite 3x3 matrix, normalised so that |calibrated| equals the local
// field strength given (for example from a world magnetic model, in gauss). A symmetric matrix
// fixes the rotation that an ellipsoid fit cannot see: a soft-iron rotation of the sensor axes is
// indistinguishable from a mounting rotation and is left to the mounting.
// Fit: the algebraic ellipsoid fit (smallest singular vector of the quadric design matrix, on
// centred and scaled data), refined by Gauss-Newton on the geometric residual
// |soft_iron * (raw - offset)| - field_strength.
// Coverage: the samples must span the sphere of directions. The coverage figure is the smallest
// eigenvalue of the mean outer product of the calibrated unit vectors: 1/3 for a uniformly
// covered sphere, 0 when all samples lie in one plane (a level turn only). Below min_coverage
// the fit throws: the soft iron along the missing direction is not determined.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "calib/imu/sensor_log.h"

namespace boresight {

struct MagCalibrationOptions {
  int min_samples = 50;         // fewer samples throw
  double min_coverage = 0.05;   // smallest eigenvalue of the direction scatter (max 1/3)
  double max_axis_ratio = 3.0;  // largest / smallest soft-iron gain; larger throws
  bool refine = true;           // Gauss-Newton refinement after the algebraic fit
  int max_iterations = 30;      // of the refinement
  int mag_instance = 0;         // samples of other instances are ignored
};

struct MagCalibration {
  Eigen::Vector3d offset_in_imu_gauss = Eigen::Vector3d::Zero();  // hard iron
  Eigen::Matrix3d soft_iron = Eigen::Matrix3d::Identity();        // raw -> calibrated
  double field_strength_gauss = 0.0;  // |calibrated| the fit normalises to
  double rms_residual_gauss = 0.0;    // rms of |calibrated| - field_strength
  double coverage = 0.0;              // see the file comment
  std::int64_t sample_count = 0;
};

// Fits the calibration to raw samples. Throws std::invalid_argument when field_strength_gauss is
// not positive or there are fewer than min_samples samples, std::runtime_error (with the figure)
// when the samples do not determine an ellipsoid, the coverage is below min_coverage or the axis
// ratio above max_axis_ratio.
MagCalibration CalibrateMagnetometer(const std::vector<Eigen::Vector3d>& raw_in_imu_gauss,
                                     double field_strength_gauss,
                                     const MagCalibrationOptions& options = {});
// Same, from the samples of options.mag_instance.
MagCalibration CalibrateMagnetometer(const std::vector<MagSample>& samples,
                                     double field_strength_gauss,
                                     const MagCalibrationOptions& options = {});

// soft_iron * (raw - offset).
Eigen::Vector3d ApplyMagCalibration(const MagCalibration& calibration,
                                    const Eigen::Vector3d& raw_in_imu_gauss);

}  // namespace boresight
