# Tiny and fast, for tests and golden images: a ridge across the whole region rises from 1000 m to
# ~400 m, so a path between 600 m ends must climb over it. Small grid, few points, small budget.
name: tiny-ridge
description: A ridge to climb over; small enough for tests (2000 evaluations).
region: {lon_min_deg: 0.0, lon_max_deg: 0.05, lat_min_deg: 0.0, lat_max_deg: 0.05}
bathymetry:
  source: synthetic
  seed: 3
  base_depth_m: 1000
  roughness_m: 20
  resolution: 33
  features:
    - {kind: ridge, u: 0.5, v: 0.0, u2: 0.5, v2: 1.0, height_m: 600, width: 0.08}
frame:
  projection: equirectangular  # a golden scenario (tests/golden/): keeps its images and numbers
start: {lon_deg: 0.005, lat_deg: 0.025, depth_m: 600}
goal: {lon_deg: 0.045, lat_deg: 0.025, depth_m: 600}
path:
  route_points: 8
planner:
  algorithms: [amfa]
  population: 12
  evaluations: 2000
  seed: 1
render:
  width_px: 640
  height_px: 480
