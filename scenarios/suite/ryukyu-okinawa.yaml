# Benchmark suite (issue 14): island arc (Ryukyu arc, Okinawa; East China Sea to Philippine Sea, Pacific).
# The straight line is blocked and the best known length is in reference.csv (docs/suite.md).
name: ryukyu-okinawa
description: >-
  Okinawa Trough (seabed ~1500 m) to the Ryukyu Trench slope (~6500 m) at 300 m, staying deeper
  than 200 m with 30 m clearance, so Okinawa and the arc's platform shallower than 230 m are
  obstacles. The 274 km straight line crosses the platform at Okinawa (land in ETOPO5 near
  127.6-128.0°E, 26.2-26.8°N); the path goes north-east first and crosses the arc through a deeper
  saddle near 128.1°E, 27.2°N before descending the trench slope, with a 20° pitch limit.
region: {lon_min_deg: 126.0, lon_max_deg: 130.0, lat_min_deg: 24.5, lat_max_deg: 28.5}
bathymetry: {source: etopo5}
start: {lon_deg: 126.9, lat_deg: 27.3, depth_m: 300}
goal: {lon_deg: 128.9, lat_deg: 25.6, depth_m: 300}
vehicle: {min_clearance_m: 30, min_depth_m: 200, max_pitch_deg: 20, speed_m_s: 1.8}
planner: {algorithms: [amfa, fa, pso, ga], population: 40, evaluations: 40000}
