# Real relief in the western hemisphere (longitudes given as negative degrees east, so the reader
# must wrap ETOPO5's 0–360° axis). Molokai, Lanai, Maui and Kahoolawe sit on one platform whose
# ETOPO5 nodes lie between 100 m deep and land, ringed by 500–2000 m slopes: at 400 m the vehicle
# must go round it, from the Kaiwi Channel to the deep water south-east of Maui.
name: hawaii-maui-nui
description: >-
  Kaiwi Channel (157.35°W, 21.0°N) to south-east of Maui (156.0°W, 20.6°N) at 400 m, round the
  Maui Nui platform; ETOPO5, horizontal lengths compressed as in the paper.
region: {lon_min_deg: -157.5, lon_max_deg: -155.8, lat_min_deg: 20.3, lat_max_deg: 21.4}
bathymetry:
  source: etopo5
start: {lon_deg: -157.35, lat_deg: 21.0, depth_m: 400}   # ETOPO5 seabed ~650 m here
goal: {lon_deg: -156.0, lat_deg: 20.6, depth_m: 400}     # seabed ~1900 m
frame:
  horizontal_compression: 111.12
vehicle:
  min_clearance_m: 30
planner:
  algorithms: [amfa, pso]
  runs: 3
render:
  camera: {azimuth_deg: 200, elevation_deg: 40}
