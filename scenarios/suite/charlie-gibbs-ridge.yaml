# Benchmark suite (issue 14): mid-ocean ridge and fracture zone (Mid-Atlantic Ridge, Charlie-Gibbs FZ; North Atlantic), long.
# The straight line is blocked and the best known length is in reference.csv (docs/suite.md).
name: charlie-gibbs-ridge
description: >-
  Across the Mid-Atlantic Ridge at 2850 m for a deep vehicle that must stay deeper than 2700 m
  with 100 m clearance (max depth 4500 m), so the ridge crest shallower than 2800 m is an
  obstacle. The 686 km straight line at about 54°N crosses the crest's massif north of the
  Charlie-Gibbs Fracture Zone (seabed to ~1200 m); the path drops south to the fracture zone's
  deep east-west trough near 52.7°N, follows it east across the ridge axis, and climbs back north-
  east: ETOPO5's crest is a field of small highs, so many nearby routes are almost as good.
region: {lon_min_deg: -42.0, lon_max_deg: -24.0, lat_min_deg: 49.0, lat_max_deg: 56.0}
bathymetry: {source: etopo5}
start: {lon_deg: -38.5, lat_deg: 54.5, depth_m: 2850}
goal: {lon_deg: -28.0, lat_deg: 54.0, depth_m: 2850}
vehicle: {min_clearance_m: 100, min_depth_m: 2700, max_depth_m: 4500, speed_m_s: 1.5}
planner: {algorithms: [amfa, fa, pso, ga], population: 40, evaluations: 60000}
