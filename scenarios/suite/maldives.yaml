# Benchmark suite (issue 14): atoll chain on a plateau (Maldives; Indian Ocean).
# The straight line is blocked and the best known length is in reference.csv (docs/suite.md).
name: maldives
description: >-
  Deep water west of the Maldives (seabed ~3600 m) to the east side (~2600 m) at 300 m, staying
  deeper than 100 m with 30 m clearance, so the atolls (land and reef flats in ETOPO5) are
  obstacles but the plateau's inner sea (~220-300 m) is not. The 318 km straight line crosses the
  atolls of the plateau; the short way climbs onto the plateau and crosses its inner sea near
  4.7°N, while going round the southern end of the chain (near 2.2°N) is over 1.5 times the
  straight line: two very different homotopy classes, and BIT* at its default 1 s took the long
  one.
region: {lon_min_deg: 71.5, lon_max_deg: 75.0, lat_min_deg: 2.0, lat_max_deg: 6.0}
bathymetry: {source: etopo5}
start: {lon_deg: 71.9, lat_deg: 4.6, depth_m: 300}
goal: {lon_deg: 74.5, lat_deg: 3.4, depth_m: 300}
vehicle: {min_clearance_m: 30, min_depth_m: 100, max_pitch_deg: 30, speed_m_s: 1.5}
planner: {algorithms: [amfa, fa, pso, ga], population: 40, evaluations: 40000}
