# Benchmark suite (issue 14): shallow strait (Bab-el-Mandeb; Red Sea to Gulf of Aden, Indian Ocean).
# The straight line is blocked and the best known length is in reference.csv (docs/suite.md).
name: bab-el-mandeb
description: >-
  Southern Red Sea (seabed ~250 m) to the Gulf of Aden (~900 m) at 80 m, for a shallow-rated
  vehicle (max depth 300 m, 20 m clearance, 200 m turn radius). The 434 km straight line cuts
  across the south-west corner of Yemen, so the path must go down the Red Sea and bend at the
  strait (~43.4°E, 12.65°N). The whole corridor is shallow in ETOPO5 (mostly 100–200 m), and two
  shoals rise to ~25 m, one about 140 km from the start and one at the strait, lifting the vehicle
  to within a few metres of the surface: there is almost no vertical room.
region: {lon_min_deg: 41.5, lon_max_deg: 45.5, lat_min_deg: 11.0, lat_max_deg: 15.5}
bathymetry: {source: etopo5}
start: {lon_deg: 42.0, lat_deg: 15.0, depth_m: 80}
goal: {lon_deg: 44.8, lat_deg: 12.2, depth_m: 80}
vehicle: {min_clearance_m: 20, max_depth_m: 300, min_turn_radius_m: 200, speed_m_s: 1.5}
planner: {algorithms: [amfa, fa, pso, ga], population: 40, evaluations: 40000}
