# Campaign file for `boresight resect --config resect.yaml` (paths relative to it).
control: control_points.csv
observations: observations.csv
camera: camera.yaml
out: out
world_frame: local_enu
bundle_adjustment: true
