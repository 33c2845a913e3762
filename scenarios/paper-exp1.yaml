# Liu et al. 2015, section 5.2, experiment 1 (Figure 17): both ends at 300 m across the Paracel
# Islands, where the reef platforms shoaler than 300 m are the obstacles.
name: paper-exp1
description: >-
  Paper experiment 1: (111.10°E, 17.07°N, 300 m) to (112.50°E, 16.69°N, 300 m) over ETOPO5,
  horizontal lengths compressed 111.12 times as in the paper.
region: {lon_min_deg: 111.0, lon_max_deg: 113.0, lat_min_deg: 15.5, lat_max_deg: 17.5}
bathymetry:
  source: etopo5          # NOAA NGDC 1988, 5 arc-minute, from Debian's ferret-datasets
  georeferencing: file_axis   # paper mode: nodes where the file's 0.0833341° axis says
start: {lon_deg: 111.10, lat_deg: 17.07, depth_m: 300}
goal: {lon_deg: 112.50, lat_deg: 16.69, depth_m: 300}
frame:
  horizontal_compression: 111.12   # (1852 × 60) / 1000, section 5.2
  projection: equirectangular      # paper mode: the legacy frame (docs/planning.md)
path:
  route_points: 30                 # "every path should have 30 path points"
operators:
  resistance: 0.9553               # k of eq. (10), section 5.2
planner:
  algorithms: [amfa]
  population: 40                   # 40 fireflies
  evaluations: 60000
