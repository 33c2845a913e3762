# Benchmark suite (issue 14): seamount chain (north-western Hawaiian Ridge, French Frigate Shoals; central Pacific).
# The straight line is blocked and the best known length is in reference.csv (docs/suite.md).
name: hawaiian-ridge-ffs
description: >-
  Deep water north of the Hawaiian Ridge (seabed ~4900 m) to the south side (~4700 m) at 1000 m,
  for a vehicle that must stay deeper than 900 m with 100 m clearance, so the ridge's banks
  shallower than 1000 m (the French Frigate Shoals bank, Gardner Pinnacles to its north-west,
  Necker to the east) are obstacles. The 266 km straight line runs over the north-western end of
  the French Frigate Shoals bank; the path swings west through the saddle between it and the
  Gardner bank (~167.4°W, 24.5°N).
region: {lon_min_deg: -169.0, lon_max_deg: -163.0, lat_min_deg: 21.5, lat_max_deg: 26.5}
bathymetry: {source: etopo5}
start: {lon_deg: -167.0, lat_deg: 25.6, depth_m: 1000}
goal: {lon_deg: -167.0, lat_deg: 23.2, depth_m: 1000}
vehicle: {min_clearance_m: 100, min_depth_m: 900, speed_m_s: 2.0}
planner: {algorithms: [amfa, fa, pso, ga], population: 40, evaluations: 40000}
