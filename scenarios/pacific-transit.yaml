# An ocean-basin transit across the antimeridian (issue 13): 5,090 km (geodesic) of the North
# Pacific at 1500 m, from east of Japan (158°E, 38°N) to north-east of Hawaii (143°W, 38°N), over
# abyssal plains 5–6 km deep with the Emperor Seamounts and the Hess Rise on the way. The region is
# written across 180° (155°E to 140°W) and the goal in the western convention; true metres, the
# default azimuthal equidistant frame (worst scale error 3.8 %, reported), ETOPO5 on its true grid.
name: pacific-transit
description: >-
  North Pacific transit, 158°E 38°N to 143°W 38°N at 1500 m, across the antimeridian; ETOPO5,
  true metres.
region: {lon_min_deg: 155, lon_max_deg: -140, lat_min_deg: 33, lat_max_deg: 47}
bathymetry:
  source: etopo5
start: {lon_deg: 158, lat_deg: 38, depth_m: 1500}
goal: {lon_deg: -143, lat_deg: 38, depth_m: 1500}
vehicle:
  min_clearance_m: 50
planner:
  algorithms: [amfa, pso]
  runs: 3
render:
  vertical_exaggeration: 100
