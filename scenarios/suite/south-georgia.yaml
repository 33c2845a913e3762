# Benchmark suite (issue 14): island and shelf (South Georgia; Scotia Sea, South Atlantic), long.
# The straight line is blocked and the best known length is in reference.csv (docs/suite.md).
name: south-georgia
description: >-
  South-west of South Georgia (seabed ~3000 m) to north-east of it (~3000 m) at 500 m, staying
  deeper than 300 m with 50 m clearance, so the island (about 38-36°W) and its shelf shallower
  than 350 m are obstacles. The 540 km straight line crosses the island; the path goes north round
  the shelf's north-western corner (~39°W, 53.75°S) and along its northern edge.
region: {lon_min_deg: -42.0, lon_max_deg: -32.0, lat_min_deg: -57.0, lat_max_deg: -52.0}
bathymetry: {source: etopo5}
start: {lon_deg: -40.5, lat_deg: -55.6, depth_m: 500}
goal: {lon_deg: -33.5, lat_deg: -53.0, depth_m: 500}
vehicle: {min_clearance_m: 50, min_depth_m: 300, speed_m_s: 2.0}
planner: {algorithms: [amfa, fa, pso, ga], population: 40, evaluations: 60000}
