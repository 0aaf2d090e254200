# Four frames along the small test scene's cable (tests/data/small_coastal.yaml)
# through a distorting lens, for murk-track's command-line test.
camera:
  width: 160
  height: 120
  fov_deg: 70
  distortion: {k1: -0.1, k2: 0.02}
  tilt_deg: 90
  vignetting: 0.3
  noise: {full_well_e: 10000, read_noise_e: 5, seed: 2}
trajectory:
  frame_rate: 1
  generator: {type: straight_pass, from: [-1.2, 0.06], to: [1.2, 0.24], altitude: 1.2, speed: 0.8}
