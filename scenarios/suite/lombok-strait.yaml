# Benchmark suite (issue 14): strait through an island arc (Lesser Sunda Islands, Indonesia; Indian Ocean).
# The straight line is blocked and the best known length is in reference.csv (docs/suite.md).
name: lombok-strait
description: >-
  Bali Sea (seabed ~500 m) to the top of the Java Trench slope south of Lombok (~2800 m), at 150
  m. The 164 km straight line runs over Bali, which ETOPO5 shows as land up to ~2000 m; the short
  way is east of Bali through the Lombok Strait (~115.6°E), so the path turns south there. On the
  5′ grid the way in over the Bali Sea shelf and the strait's southern exit are sills only ~100 m
  deep, so with 30 m clearance the vehicle must also climb from 150 m to 70 m or shallower twice;
  a 300 m turn radius and 20° pitch limit shape the trajectory.
region: {lon_min_deg: 114.5, lon_max_deg: 116.5, lat_min_deg: -10.0, lat_max_deg: -7.5}
bathymetry: {source: etopo5}
start: {lon_deg: 115.0, lat_deg: -7.9, depth_m: 150}
goal: {lon_deg: 115.5, lat_deg: -9.3, depth_m: 150}
vehicle: {min_clearance_m: 30, max_pitch_deg: 20, min_turn_radius_m: 300, speed_m_s: 1.5}
planner: {algorithms: [amfa, fa, pso, ga], population: 40, evaluations: 40000}
