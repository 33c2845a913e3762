# Benchmark suite (issue 14): synthetic maze of ridges.
# The straight line is blocked and the best known length is in reference.csv (docs/suite.md).
name: synthetic-maze
description: >-
  Three parallel north-south ridges rising from a 1500 m seabed to ~50 m, for a vehicle that must
  stay deeper than 300 m with 30 m clearance: each ridge is a wall, open only at one end — the
  first and third at the north, the middle one at the south — so the path from the west side (800
  m) to the east side must snake north, south and north again round the ends (about twice the 39
  km straight line). Optimizers that cut over the middle ridge fail the final check.
region: {lon_min_deg: 20.0, lon_max_deg: 20.5, lat_min_deg: -30.4, lat_max_deg: -30.0}
bathymetry:
  source: synthetic
  seed: 14
  base_depth_m: 1500
  roughness_m: 30
  resolution: 161
  features:
    - {kind: ridge, u: 0.25, v: 0.0, u2: 0.25, v2: 0.7, height_m: 1450, width: 0.025}
    - {kind: ridge, u: 0.5, v: 0.3, u2: 0.5, v2: 1.0, height_m: 1450, width: 0.025}
    - {kind: ridge, u: 0.75, v: 0.0, u2: 0.75, v2: 0.7, height_m: 1450, width: 0.025}
start: {lon_deg: 20.05, lat_deg: -30.2, depth_m: 800}
goal: {lon_deg: 20.45, lat_deg: -30.2, depth_m: 800}
vehicle: {min_clearance_m: 30, min_depth_m: 300, max_pitch_deg: 25, speed_m_s: 1.5}
planner: {algorithms: [amfa, fa, pso, ga], population: 40, evaluations: 40000}
