# Benchmark suite (issue 14): synthetic canyon.
# The straight line is blocked and the best known length is in reference.csv (docs/suite.md).
name: synthetic-zigzag-canyon
description: >-
  A zigzag (N-shaped) canyon cut 900 m into a ~200 m deep shelf (floor ~1100 m), the vehicle
  confined between 350 m (min depth) and 1000 m (max depth) with 30 m clearance and a 150 m turn
  radius, so it can only travel inside the canyon. Start and goal are at 700 m at the canyon's two
  ends; the straight line between them crosses the shelf, and the path must follow the three legs,
  cutting the inside of each bend.
region: {lon_min_deg: -20.3, lon_max_deg: -20.0, lat_min_deg: 10.0, lat_max_deg: 10.3}
bathymetry:
  source: synthetic
  seed: 21
  base_depth_m: 200
  roughness_m: 20
  resolution: 161
  features:
    - {kind: canyon, u: 0.1, v: 0.15, u2: 0.3, v2: 0.85, height_m: 900, width: 0.04}
    - {kind: canyon, u: 0.3, v: 0.85, u2: 0.7, v2: 0.15, height_m: 900, width: 0.04}
    - {kind: canyon, u: 0.7, v: 0.15, u2: 0.9, v2: 0.85, height_m: 900, width: 0.04}
start: {lon_deg: -20.27, lat_deg: 10.045, depth_m: 700}
goal: {lon_deg: -20.03, lat_deg: 10.255, depth_m: 700}
vehicle: {min_clearance_m: 30, min_depth_m: 350, max_depth_m: 1000, min_turn_radius_m: 150, speed_m_s: 1.5}
planner: {algorithms: [amfa, fa, pso, ga], population: 40, evaluations: 40000}
