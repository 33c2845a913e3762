# Benchmark suite (issue 14): strait between shelves (Iceland, Denmark Strait; North Atlantic), long.
# The straight line is blocked and the best known length is in reference.csv (docs/suite.md).
name: denmark-strait
description: >-
  South of Iceland (seabed ~770 m) to the Iceland Sea north-east of it (~890 m) at 400 m, for a
  vehicle that must stay deeper than 300 m with 50 m clearance, so the whole Iceland shelf
  shallower than 350 m is an obstacle, and with a 15° pitch limit. The 654 km straight line
  crosses Iceland. The shortest way found goes west round the Iceland shelf and through the
  Denmark Strait between it and the Greenland shelf (65-67°N, 25-28°W), about 1020 km: a long
  transit whose detour is most of the straight line's length again.
region: {lon_min_deg: -32.0, lon_max_deg: -12.0, lat_min_deg: 62.0, lat_max_deg: 69.0}
bathymetry: {source: etopo5}
start: {lon_deg: -22.0, lat_deg: 63.0, depth_m: 400}
goal: {lon_deg: -17.0, lat_deg: 68.5, depth_m: 400}
vehicle: {min_clearance_m: 50, min_depth_m: 300, max_pitch_deg: 15, speed_m_s: 2.5}
planner: {algorithms: [amfa, fa, pso, ga], population: 40, evaluations: 60000}
