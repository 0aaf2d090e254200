# The cable tracker's parameters: these are the built-in defaults
# (client/tracker/tracker_params.h; a test keeps the two equal). Lengths are
# fractions of the image width, so one set serves every resolution. Chosen on
# synthetic frames and on murk renders of clear, coastal and turbid water at
# several altitudes (docs/evaluation.md), never for particular frames.
preprocess:
  channel: green          # luma | red | green | blue: blue-green water leaves green the most contrast
  clahe_clip: 2.5         # CLAHE clip limit (0: no equalisation)
  clahe_tiles: 6          # tiles across the width
  blur_sigma: 0.004       # Gaussian blur of the frame
segments:
  lsd_scale: 0.8          # the line segment detector works on the frame scaled by this
  min_length: 0.08        # shortest segment (after merging fragments)
  max_segments: 80        # the longest are kept
  merge_angle_deg: 2      # collinear fragments of one edge merge when this parallel,
  merge_distance: 0.006   # this near each other's line,
  merge_gap: 0.3          # and no further apart than this
cable:
  min_width: 0.01         # band between the two edges
  max_width: 0.2
  parallel_deg: 6         # largest angle between the two edges
  max_bend: 0.1           # the centreline may bow this far over half the frame (0: straight lines)
  pair_overlap: 0.25      # the edges overlap by this much of the shorter one
  polarity: either        # dark | bright | either
  band_contrast: 0.5      # a point supports the band when its Weber contrast with both sides exceeds this x the texture
  texture_scale: 2.0      # the texture (10-90 % spread of the seabed's relative brightness) at this x the band's width
  min_contrast: 1.0       # a cable's median contrast over its supporting points, in texture units,
  min_weber: 0.3          # or its median Weber contrast (sand ripples shade 0.1-0.26; 0: off)
  acquire_support: 0.5    # supported fraction of the centreline to start a track
  track_support: 0.3      # and to update a running one (partly hidden cables)
track:
  offset_noise: 0.006     # measurement standard deviation of the offset
  angle_noise_deg: 1.5
  offset_accel: 0.1       # process noise: offset acceleration, per s^2
  angle_accel_deg: 10     # angle acceleration, deg per s^2
  initial_offset_rate: 0.3      # a new track's rate uncertainty, per s
  initial_angle_rate_deg: 30
  gate: 13.8              # Mahalanobis gate, chi-square with 2 degrees of freedom (99.9 %)
  max_coast_s: 1.5        # hold the track this long without a measurement
  roi_margin: 0.04        # region of interest: the prediction +- this + 3 sigma + half the widest cable
  polyline_points: 17     # points of the reported centreline
