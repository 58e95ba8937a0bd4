// Rotations: elementary rotations, yaw/pitch/roll, omega/phi/kappa, fixed frame changes.
//
// All angles in radians. Matrices are active rotations that map coordinates of the frame named
// second into the frame named first (`ned_from_imu * v_in_imu = v_in_ned`).
//
// Yaw/pitch/roll (aerospace, intrinsic z-y'-x''), for any body frame b with x forward, y right,
// z down (the IMU box):
//   ned_from_b = Rz(yaw) * Ry(pitch) * Rx(roll)
// yaw from north towards east, pitch positive with the nose (x) up, roll positive with the right
// side (y) down. Output ranges: yaw [0, 2 pi), pitch [-pi/2, pi/2], roll (-pi, pi].
//
// Omega/phi/kappa (photogrammetric), in a projected or local ENU world frame:
//   world_from_cam_photo = Rx(omega) * Ry(phi) * Rz(kappa)
// Output ranges: omega (-pi, pi], phi [-pi/2, pi/2], kappa (-pi, pi].
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace boresight {

// Right-handed rotations about the x, y and z axes by angle_rad.
Eigen::Matrix3d RotX(double angle_rad);
Eigen::Matrix3d RotY(double angle_rad);
Eigen::Matrix3d RotZ(double angle_rad);

struct YawPitchRoll {
  double yaw_rad = 0.0;
  double pitch_rad = 0.0;
  double roll_rad = 0.0;
};

// ned_from_body = Rz(yaw) * Ry(pitch) * Rx(roll).
Eigen::Matrix3d NedFromBody(const YawPitchRoll& angles);
// Inverse of NedFromBody. At pitch = +-90 deg (gimbal lock) roll is set to 0 and yaw carries the
// whole rotation about the vertical.
YawPitchRoll YawPitchRollFromNedFromBody(const Eigen::Matrix3d& ned_from_body);

struct OmegaPhiKappa {
  double omega_rad = 0.0;
  double phi_rad = 0.0;
  double kappa_rad = 0.0;
};

// world_from_cam_photo = Rx(omega) * Ry(phi) * Rz(kappa).
Eigen::Matrix3d WorldFromCamPhoto(const OmegaPhiKappa& angles);
// Inverse of WorldFromCamPhoto. At phi = +-90 deg omega is set to 0.
OmegaPhiKappa OmegaPhiKappaFromWorldFromCamPhoto(const Eigen::Matrix3d& world_from_cam_photo);

// cam_photo (x right, y up, z backwards) from cam (x right, y down, z forward): diag(1, -1, -1).
// It is its own inverse.
Eigen::Matrix3d CamPhotoFromCam();
// enu from ned at the same origin: swaps x and y and flips z. It is its own inverse.
Eigen::Matrix3d EnuFromNed();

// Rotation vector (axis * angle, radians) <-> quaternion; angle in [0, pi].
Eigen::Vector3d RotationVectorFromQuaternion(const Eigen::Quaterniond& rotation);
Eigen::Quaterniond QuaternionFromRotationVector(const Eigen::Vector3d& rotation_vector_rad);

// Geodesic angle in [0, pi] of the rotation that takes a onto b: |log(a^-1 b)|.
double GeodesicAngleRad(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b);

// True when the matrix is a proper rotation within tolerance (orthonormal, det +1).
bool IsRotationMatrix(const Eigen::Matrix3d& matrix, double tolerance = 1e-9);

}  // namespace boresight
