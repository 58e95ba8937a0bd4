# Nikon D60 with an 18 mm lens, from a checkerboard calibration (hand-made test fixture).
model: opencv
width_px: 3872
height_px: 2592
fx_px: 2983.37     # pixels
fy_px: 2981.9
cx_px: 1935.5
cy_px: 1295.25
k1: -0.1093
k2: 0.0821
# p1, p2 and k3 are left out: they default to 0
