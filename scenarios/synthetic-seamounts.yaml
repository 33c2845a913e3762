# A 2000 m abyssal plain with two named seamounts (1700 m and 1500 m high) and six more placed from
# the seed; where they overlap they break the surface as two islands, the higher 546 m above sea
# level, with saddles a few hundred metres deep between the summits. Start and goal are at 1200 m;
# nothing keeps the vehicle that deep, so paths go round the islands or climb over a saddle.
# True metres.
name: synthetic-seamounts
description: Seamount field on a seeded synthetic seabed; start and goal at 1200 m.
region: {lon_min_deg: -30.2, lon_max_deg: -29.8, lat_min_deg: 35.0, lat_max_deg: 35.3}
bathymetry:
  source: synthetic
  seed: 42
  base_depth_m: 2000
  roughness_m: 80
  random_seamounts: 6
  features:
    - {kind: seamount, u: 0.4, v: 0.45, height_m: 1700, width: 0.08}
    - {kind: seamount, u: 0.65, v: 0.6, height_m: 1500, width: 0.06}
frame:
  projection: equirectangular  # a golden scenario (tests/golden/): keeps its images and numbers
start: {lon_deg: -30.15, lat_deg: 35.05, depth_m: 1200}
goal: {lon_deg: -29.85, lat_deg: 35.25, depth_m: 1200}
planner:
  algorithms: [amfa, fa, pso, ga]
  runs: 5
render:
  vertical_exaggeration: 3
