# A bent submarine canyon cut 700 m into an 800 m deep shelf (2,200 m deep where its two arms meet):
# the ends lie 1300–1400 m down in the canyon, and the vehicle must stay deeper than 900 m
# (vehicle.min_depth_m), below the shelf, so the only way through is along the bend (the straight
# line cuts the rock). True metres.
name: synthetic-canyon
description: A path along a bent canyon cut into an 800 m deep synthetic shelf; the vehicle must stay deeper than 900 m, so it cannot climb out over the shelf.
region: {lon_min_deg: 10.0, lon_max_deg: 10.3, lat_min_deg: 40.0, lat_max_deg: 40.25}
bathymetry:
  source: synthetic
  seed: 7
  base_depth_m: 800
  roughness_m: 40
  resolution: 129
  features:
    - {kind: canyon, u: 0.05, v: 0.2, u2: 0.5, v2: 0.7, height_m: 700, width: 0.05}
    - {kind: canyon, u: 0.5, v: 0.7, u2: 0.95, v2: 0.25, height_m: 700, width: 0.05}
start: {lon_deg: 10.03, lat_deg: 40.055, depth_m: 1300}  # canyon head, u 0.1, v 0.22
goal: {lon_deg: 10.27, lat_deg: 40.07, depth_m: 1400}    # canyon mouth, u 0.9, v 0.28
vehicle:
  min_clearance_m: 15
  min_depth_m: 900  # below the shelf: the canyon is the only way
planner:
  algorithms: [amfa, fa, pso, ga]
  seed: 2015
render:
  vertical_exaggeration: 4
  contour_interval_m: 100
