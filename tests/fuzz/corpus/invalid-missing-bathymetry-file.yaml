# a relative path resolves against this file's folder
region: {lon_min_deg: 111, lon_max_deg: 113, lat_min_deg: 15.5, lat_max_deg: 17.5}
bathymetry:
  source: file
  path: grids/missing.asc
start: {lon_deg: 111.1, lat_deg: 17.07, depth_m: 300}
goal: {lon_deg: 112.5, lat_deg: 16.69, depth_m: 300}
