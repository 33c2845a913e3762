# Benchmark suite (issue 14): shelf edge (Agulhas Bank, South Africa; Atlantic to Indian Ocean), long.
# The straight line is blocked and the best known length is in reference.csv (docs/suite.md).
name: agulhas-bank
description: >-
  West-coast slope of South Africa (seabed ~1500 m) to the slope off the south coast (~1800 m) at
  400 m, staying deeper than 300 m with 50 m clearance and a 30° pitch limit, so the continental
  shelf and the Agulhas Bank shallower than 350 m are obstacles. The 856 km straight line crosses
  the continent; the path follows the shelf edge south-east to the bank's southern tip near 21°E,
  37°S and back north-east: a long transit hugging a shelf edge, where any shortcut hits the bank.
region: {lon_min_deg: 15.5, lon_max_deg: 27.0, lat_min_deg: -38.5, lat_max_deg: -32.0}
bathymetry: {source: etopo5}
start: {lon_deg: 16.5, lat_deg: -33.0, depth_m: 400}
goal: {lon_deg: 25.5, lat_deg: -34.8, depth_m: 400}
vehicle: {min_clearance_m: 50, min_depth_m: 300, max_pitch_deg: 30, speed_m_s: 2.0}
planner: {algorithms: [amfa, fa, pso, ga], population: 40, evaluations: 60000}
