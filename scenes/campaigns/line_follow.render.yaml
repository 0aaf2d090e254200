# Follow the survey line's export cable (scenes/survey_line.yaml) from its
# start over its buried stretch to the telecom crossing: 9.5 m at 0.5 m/s.
# Camera as in ../render/survey_follow_cable.yaml.
camera:
  width: 320
  height: 240
  fov_deg: 70
  distortion: {k1: -0.12, k2: 0.03}
  flat_port: true
  vignetting: 0.3
  tilt_deg: 75
  sensor: cie_srgb
  auto_exposure: true
  noise: {full_well_e: 10000, read_noise_e: 5, seed: 3}
trajectory:
  frame_rate: 2
  duration_s: 19
  generator:
    type: follow_cable
    cable: export
    altitude: 2.0
    lateral_offset: 0.2
    speed: 0.5
    heading_noise_deg: 2
    seed: 11
