# Benchmark suite (issue 14): island and shelf, closed strait (Tasmania, Bass Strait; Tasman Sea / Southern Ocean), long.
# The straight line is blocked and the best known length is in reference.csv (docs/suite.md).
name: tasmania
description: >-
  East of Tasmania (seabed ~1350 m) to west of it (~580 m) at 300 m, staying deeper than 100 m
  with 30 m clearance. The 387 km straight line crosses Tasmania; Bass Strait to the north is only
  40-75 m deep in ETOPO5 and so closed to this vehicle, which must go round the south of the
  island along the shelf edge, near 44°S: about 1.75 times the straight line.
region: {lon_min_deg: 143.0, lon_max_deg: 150.0, lat_min_deg: -45.0, lat_max_deg: -39.0}
bathymetry: {source: etopo5}
start: {lon_deg: 148.8, lat_deg: -42.0, depth_m: 300}
goal: {lon_deg: 144.2, lat_deg: -41.5, depth_m: 300}
vehicle: {min_clearance_m: 30, min_depth_m: 100, speed_m_s: 2.0}
planner: {algorithms: [amfa, fa, pso, ga], population: 40, evaluations: 60000}
