# Benchmark suite (issue 14): synthetic field of seamounts.
# The straight line is blocked and the best known length is in reference.csv (docs/suite.md).
name: synthetic-seamount-field
description: >-
  Nine seamounts in a diamond, rising from 3000 m to summits within ~300 m of the surface, for a
  vehicle that must stay deeper than 1500 m with 50 m clearance: their flanks shallower than 1550
  m merge into one blocking massif, with only the southernmost seamount standing apart. The 100 km
  straight line east-west at 1700 m runs over three of them; the shortest way found goes round the
  field's southern side between the diamond and its southernmost seamount (near 5.3°N), and the
  way round the north of the field is longer.
region: {lon_min_deg: 160.0, lon_max_deg: 161.0, lat_min_deg: 5.0, lat_max_deg: 6.0}
bathymetry:
  source: synthetic
  seed: 33
  base_depth_m: 3000
  roughness_m: 100
  resolution: 161
  features:
    - {kind: seamount, u: 0.22, v: 0.5, height_m: 2800, width: 0.05}
    - {kind: seamount, u: 0.36, v: 0.38, height_m: 2800, width: 0.05}
    - {kind: seamount, u: 0.36, v: 0.64, height_m: 2800, width: 0.05}
    - {kind: seamount, u: 0.5, v: 0.5, height_m: 2900, width: 0.06}
    - {kind: seamount, u: 0.5, v: 0.22, height_m: 2700, width: 0.05}
    - {kind: seamount, u: 0.5, v: 0.78, height_m: 2700, width: 0.05}
    - {kind: seamount, u: 0.64, v: 0.38, height_m: 2800, width: 0.05}
    - {kind: seamount, u: 0.64, v: 0.64, height_m: 2800, width: 0.05}
    - {kind: seamount, u: 0.78, v: 0.5, height_m: 2800, width: 0.05}
start: {lon_deg: 160.05, lat_deg: 5.5, depth_m: 1700}
goal: {lon_deg: 160.95, lat_deg: 5.5, depth_m: 1700}
vehicle: {min_clearance_m: 50, min_depth_m: 1500, max_pitch_deg: 20, speed_m_s: 2.0}
planner: {algorithms: [amfa, fa, pso, ga], population: 40, evaluations: 40000}
