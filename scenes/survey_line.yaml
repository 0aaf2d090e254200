# A survey line (issue 18): an export cable given in three sections, exposed,
# buried for 2 m under the sand, exposed again, crossed by a thinner telecom
# cable, over rippled sand in coastal water, lit by the vehicle's two LED
# spots. The example campaign films it (scenes/campaigns/example.yaml).
name: survey_line
description: Export cable exposed / buried 2 m / exposed, crossed by a telecom cable; two vehicle LED spots.

domain:
  size: [12, 8, 5]
  origin: [-6, -4, 0]
  lateral: periodic        # a laterally infinite slab of water
  top: open
  bottom: seabed

water:
  preset: coastal

seabed:
  albedo: sand
  heightfield:
    type: ripples
    amplitude: 0.03        # metres
    wavelength: 0.4
    direction_deg: 30
    seed: 7

objects:
  - type: cable
    id: export
    radius: 0.06
    albedo: [[400, 0.04], [500, 0.05], [600, 0.06]]
    sections:                # each continues from the previous one's end
      - points: [[-6, -0.5, 0.06], [-3, 0.1, 0.06], [-1, 0.2, 0.06]]
      - points: [[1, -0.1, 0.06]]
        burial: 0.1          # its top 10 cm under the sand
      - points: [[3.5, 0.1, 0.06], [6, 0.5, 0.06]]
  - type: cable
    id: telecom              # crosses the export cable near x = 3
    points: [[2, -4, 0.03], [4, 4, 0.03]]
    curve: polyline
    radius: 0.03
    albedo: 0.08
  - type: rock
    center: [-3.5, 1.6, 0.1]
    radius: 0.3
    albedo: rock

vehicle:
  position: [0, 0, 2]      # 2 m above the seabed
  yaw_deg: 0               # heading along +x, following the cable

lights:
  - type: spot
    name: port_led
    mount: vehicle
    offset: [0.4, 0.4, -0.15]   # vehicle frame: x forward, y port, z up
    aim: [0.3, -0.1, -1]
    inner_deg: 25
    outer_deg: 40
    power_w: 20
    spectrum: white_led
  - type: spot
    name: starboard_led
    mount: vehicle
    offset: [0.4, -0.4, -0.15]
    aim: [0.3, 0.1, -1]
    inner_deg: 25
    outer_deg: 40
    power_w: 20
    spectrum: white_led

solver:
  quality: default
