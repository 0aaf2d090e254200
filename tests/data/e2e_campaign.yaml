# The end-to-end test (tests/e2e/quickstart_test.sh): the quick start's flow
# on the survey scene with a small camera, one sequence.
name: e2e
scenes: [../../scenes/auv_survey.yaml]
waters: [coastal]
trajectories:
  - {name: follow, render: e2e_follow.render.yaml}
report: {worst_sequences: 1}
