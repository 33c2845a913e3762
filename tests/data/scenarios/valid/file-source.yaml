# A GDAL-readable grid next to the scenario, given by a relative path; values are depths.
name: file source
region:
  lon_min_deg: 111.0
  lon_max_deg: 113.0
  lat_min_deg: 15.5
  lat_max_deg: 17.0
bathymetry:
  source: file
  path: grids/tiny.asc
  variable: ""
  sign: depth
  nodata: fill
start: {lon_deg: 111.2, lat_deg: 15.6, depth_m: 100}
goal: {lon_deg: 112.9, lat_deg: 16.9, depth_m: 100}
