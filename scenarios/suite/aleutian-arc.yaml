# Benchmark suite (issue 14): island arc (Aleutians, Umnak and Samalga Pass; Bering Sea to North Pacific).
# The straight line is blocked and the best known length is in reference.csv (docs/suite.md).
name: aleutian-arc
description: >-
  Bering Sea (seabed ~1700 m) to the Aleutian Trench slope (~4300 m) at 300 m with 30 m clearance,
  a 500 m turn radius and a 20° pitch limit. The 264 km straight line crosses the arc at Umnak
  Island (land in ETOPO5); the path goes south-west along the arc and crosses it at ~169.3°W,
  where the shallow shelf of the pass (Samalga Pass) lifts the vehicle to within a few tens of
  metres of the surface, then turns south-east.
region: {lon_min_deg: -172.0, lon_max_deg: -165.0, lat_min_deg: 51.5, lat_max_deg: 55.0}
bathymetry: {source: etopo5}
start: {lon_deg: -168.5, lat_deg: 54.6, depth_m: 300}
goal: {lon_deg: -167.5, lat_deg: 52.3, depth_m: 300}
vehicle: {min_clearance_m: 30, min_turn_radius_m: 500, max_pitch_deg: 20, speed_m_s: 2.0}
planner: {algorithms: [amfa, fa, pso, ga], population: 40, evaluations: 40000}
