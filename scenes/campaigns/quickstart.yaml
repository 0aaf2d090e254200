# The quick start (scripts/quickstart.sh): the survey scene in coastal water,
# filmed along its cable at 2 m altitude under the vehicle's lamps, with sensor
# noise. One sequence: one solve, one stream, the tracker on every frame.
name: quickstart
scenes: [../auv_survey.yaml]
waters: [coastal]
altitudes: [2]
trajectories:
  - {name: follow, render: ../render/survey_follow_cable.yaml}
lights:
  - {name: lamps, vehicle: true, sun: false}
noise:
  - {name: sensor, full_well_e: 10000, read_noise_e: 5, seed: 3}
tracker: ../../client/tracker/default.yaml
report: {worst_sequences: 1}
