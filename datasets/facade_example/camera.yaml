# true camera of the simulated campaign (seed 7)
# Pinhole camera with Brown-Conrady distortion, OpenCV order (k1, k2, p1, p2, k3).
# Frame cam: x right, y down, z along the optical axis. Pixels: the centre of the
# top-left pixel is (0, 0). fx_px, fy_px, cx_px, cy_px in pixels; k1 ... k3 dimensionless.
model: opencv
width_px: 4288
height_px: 2848
fx_px: 3650
fy_px: 3650
cx_px: 2150.3
cy_px: 1418.7
k1: -0.085
k2: 0.11
p1: 4e-04
p2: -2e-04
k3: 0
