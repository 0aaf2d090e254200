# A pass square across the survey line's export cable where it is exposed,
# 3 m along it: the cable enters the view, crosses it and leaves, so the
# frames before and after measure false alarms. Camera as in
# cross_pass.render.yaml.
camera:
  width: 320
  height: 240
  fov_deg: 70
  distortion: {k1: -0.12, k2: 0.03}
  flat_port: true
  vignetting: 0.3
  tilt_deg: 90
  sensor: cie_srgb
  auto_exposure: true
  noise: {full_well_e: 10000, read_noise_e: 5, seed: 5}
trajectory:
  frame_rate: 2
  generator:
    type: crossing_pass
    cable: export
    at_m: 3
    angle_deg: 90
    length: 7.6
    altitude: 2.0
    speed: 0.5
