# A point lamp in an open box of isotropic water over a black seabed: the
# multiple scattering a camera 1.15 m up sees, without a phase function's
# truncation, seabed light or sides in play (docs/validation.md, "A lamp's
# multiple scattering and the grid"). Seed 100's water (a = 0.39, b = 0.42 1/m).
#   radiance_at --scene bench/validation/lamp_box_isotropic.yaml --point 15.336,21.13,1.15
name: lamp_box_isotropic
spectrum: {bands: [450, 500, 550]}
domain: {size: [30, 40, 8.74831], lateral: open, top: open, bottom: seabed}
water: {absorption: 0.390907, scattering: 0.416929, phase: isotropic}
seabed: {albedo: 0.0}
lights:
  - {type: point, position: [15.91019, 20.5249, 4.67046], power_w: 100}
solver: {quality: default}
