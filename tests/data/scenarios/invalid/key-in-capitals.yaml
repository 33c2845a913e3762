# a key in capitals
region: {lon_min_deg: 111, lon_max_deg: 113, lat_min_deg: 15.5, lat_max_deg: 17.5}
bathymetry: {source: etopo5}
start: {lon_deg: 111.1, lat_deg: 17.07, depth_m: 300}
goal: {lon_deg: 112.5, lat_deg: 16.69, depth_m: 300}
planner:
  SEED: 7
