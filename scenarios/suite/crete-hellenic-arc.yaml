# Benchmark suite (issue 14): island arc (Hellenic arc, Crete; eastern Mediterranean).
# The straight line is blocked and the best known length is in reference.csv (docs/suite.md).
name: crete-hellenic-arc
description: >-
  Cretan Sea (seabed ~1400 m) to the Libyan Sea (~2000 m), at 500 m with 50 m clearance. Crete —
  in ETOPO5 an island from 23.6°E to 26.2°E, its relief smoothed to under 400 m — lies across the
  156 km straight line. The shortest way round passes the island's eastern tip near 26.3°E, over a
  ~250 m deep shelf (so the vehicle climbs from 500 m to 200 m or shallower), and nearly doubles
  the distance. A planner that improves the straight line locally must first find a way round one
  end of the island.
region: {lon_min_deg: 23.0, lon_max_deg: 27.0, lat_min_deg: 34.0, lat_max_deg: 36.3}
bathymetry: {source: etopo5}
start: {lon_deg: 24.9, lat_deg: 35.9, depth_m: 500}
goal: {lon_deg: 25.0, lat_deg: 34.5, depth_m: 500}
vehicle: {min_clearance_m: 50, max_pitch_deg: 25, speed_m_s: 2.0}
planner: {algorithms: [amfa, fa, pso, ga], population: 40, evaluations: 40000}
