# The example campaign (docs/evaluation.md): the survey line (an export cable
# exposed, buried for 2 m, exposed, crossed by a telecom cable) filmed along
# the export cable and across it, in clear, coastal and turbid water at 1.5, 3
# and 5 m altitude, lit by the vehicle's lamps, with sensor noise: 18 sequences.
#   murk-track campaign scenes/campaigns/example.yaml -o report/   (with a server)
#   murk-track expand scenes/campaigns/example.yaml -o sequences/  (files for murk solve / render)
name: example
servers: ["127.0.0.1:50051"]
scenes: [../survey_line.yaml]                # paths are relative to this file
waters: [clear_ocean, coastal, turbid_harbor]
altitudes: [1.5, 3, 5]                       # m above the seabed
trajectories:
  - {name: follow, render: line_follow.render.yaml}
  - {name: cross, render: line_cross.render.yaml}
lights:
  - {name: lamps, vehicle: true, sun: false}
noise:
  - {name: sensor, full_well_e: 10000, read_noise_e: 5, seed: 3}
tracker: ../../client/tracker/default.yaml
evaluation: {offset_tolerance: 0.05, angle_tolerance_deg: 5, min_overlap: 0.5, min_visible: 0.05}
report: {worst_sequences: 3}
