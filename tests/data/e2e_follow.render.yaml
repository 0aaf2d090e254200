# The end-to-end test: follow the survey scene cable at 2 m with a small camera.
camera: {width: 96, height: 72, fov_deg: 70, tilt_deg: 90, noise: {full_well_e: 10000, read_noise_e: 5, seed: 2}}
trajectory:
  frame_rate: 2
  duration_s: 3
  generator: {type: follow_cable, altitude: 2.0, speed: 0.5, seed: 4}
