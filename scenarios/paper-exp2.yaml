# Liu et al. 2015, section 5.2, experiment 2 (Figure 18): the ends at different depths, 230 m and
# 450 m, across the same Paracel Islands region.
name: paper-exp2
description: >-
  Paper experiment 2: (111.30°E, 15.87°N, 230 m) to (112.80°E, 17.11°N, 450 m) over ETOPO5,
  horizontal lengths compressed 111.12 times as in the paper.
region: {lon_min_deg: 111.0, lon_max_deg: 113.0, lat_min_deg: 15.5, lat_max_deg: 17.5}
bathymetry:
  source: etopo5
  georeferencing: file_axis   # paper mode: nodes where the file's 0.0833341° axis says
start: {lon_deg: 111.30, lat_deg: 15.87, depth_m: 230}
goal: {lon_deg: 112.80, lat_deg: 17.11, depth_m: 450}
frame:
  horizontal_compression: 111.12
  projection: equirectangular      # paper mode: the legacy frame (docs/planning.md)
path:
  route_points: 30
operators:
  resistance: 0.9553
planner:
  algorithms: [amfa]
  population: 40
  evaluations: 60000
