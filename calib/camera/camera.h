// Camera model: pinhole with Brown-Conrady distortion, OpenCV parameter order.
//
// Frame: `cam` (OpenCV/COLMAP): origin at the perspective centre, x right, y down, z along the
// optical axis into the scene. Pixels: the centre of the top-left pixel is (0, 0); u grows to the
// right, v downwards.
//
// A point X_in_cam = (X, Y, Z) with Z > 0 projects as
//   x = X / Z, y = Y / Z,  r2 = x^2 + y^2
//   radial = 1 + k1 r2 + k2 r2^2 + k3 r2^3
//   x_d = x radial + 2 p1 x y + p2 (r2 + 2 x^2)
//   y_d = y radial + p1 (r2 + 2 y^2) + 2 p2 x y
//   u_px = fx_px x_d + cx_px,   v_px = fy_px y_d + cy_px
// exactly as OpenCV's projectPoints with distortion coefficients (k1, k2, p1, p2, k3).
#pragma once

#include <array>
#include <string>

#include <Eigen/Core>

namespace boresight {

// Index of each intrinsic in the packed parameter array (the order of OpenCV's camera matrix
// entries followed by its distortion vector).
enum IntrinsicIndex : int {
  kFx = 0,
  kFy = 1,
  kCx = 2,
  kCy = 3,
  kK1 = 4,
  kK2 = 5,
  kP1 = 6,
  kP2 = 7,
  kK3 = 8,
  kNumIntrinsics = 9,
};

struct CameraIntrinsics {
  int width_px = 0;
  int height_px = 0;
  double fx_px = 0.0;  // focal length in pixels along u
  double fy_px = 0.0;  // focal length in pixels along v
  double cx_px = 0.0;  // principal point, pixel-centre convention above
  double cy_px = 0.0;
  double k1 = 0.0;  // radial distortion (dimensionless, of normalised coordinates)
  double k2 = 0.0;
  double p1 = 0.0;  // tangential (decentring) distortion
  double p2 = 0.0;
  double k3 = 0.0;

  // Packed in IntrinsicIndex order.
  [[nodiscard]] std::array<double, kNumIntrinsics> ToParams() const {
    return {fx_px, fy_px, cx_px, cy_px, k1, k2, p1, p2, k3};
  }
  static CameraIntrinsics FromParams(const double* params, int width_px, int height_px) {
    CameraIntrinsics c;
    c.width_px = width_px;
    c.height_px = height_px;
    c.fx_px = params[kFx];
    c.fy_px = params[kFy];
    c.cx_px = params[kCx];
    c.cy_px = params[kCy];
    c.k1 = params[kK1];
    c.k2 = params[kK2];
    c.p1 = params[kP1];
    c.p2 = params[kP2];
    c.k3 = params[kK3];
    return c;
  }

  // True when the pixel lies on the sensor: [-0.5, width - 0.5) x [-0.5, height - 0.5).
  [[nodiscard]] bool ContainsPixel(const Eigen::Vector2d& pixel_px) const {
    return pixel_px.x() >= -0.5 && pixel_px.y() >= -0.5 && pixel_px.x() < width_px - 0.5 &&
           pixel_px.y() < height_px - 0.5;
  }
};

// Applies the Brown-Conrady distortion to normalised coordinates (x, y). `params` holds the
// intrinsics in IntrinsicIndex order. Templated for Ceres automatic differentiation.
template <typename T>
void DistortNormalized(const T* params, const T& x, const T& y, T* x_distorted, T* y_distorted) {
  const T r2 = x * x + y * y;
  const T radial = T(1.0) + r2 * (params[kK1] + r2 * (params[kK2] + r2 * params[kK3]));
  const T two_xy = T(2.0) * x * y;
  *x_distorted = x * radial + params[kP1] * two_xy + params[kP2] * (r2 + T(2.0) * x * x);
  *y_distorted = y * radial + params[kP1] * (r2 + T(2.0) * y * y) + params[kP2] * two_xy;
}

// Projects point_in_cam (metres, any unit) to pixel_px. Returns false (and leaves pixel_px
// unset) when the point is not in front of the camera (Z <= 0).
template <typename T>
bool ProjectPointInCam(const T* params, const T* point_in_cam, T* pixel_px) {
  if (!(point_in_cam[2] > T(0.0))) return false;
  const T x = point_in_cam[0] / point_in_cam[2];
  const T y = point_in_cam[1] / point_in_cam[2];
  T x_distorted;
  T y_distorted;
  DistortNormalized(params, x, y, &x_distorted, &y_distorted);
  pixel_px[0] = params[kFx] * x_distorted + params[kCx];
  pixel_px[1] = params[kFy] * y_distorted + params[kCy];
  return true;
}

}  // namespace boresight
