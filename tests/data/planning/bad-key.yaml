# A typo in a key: `plan` must exit 2 and write nothing.
name: bad-key
region: {lon_min_deg: 0.0, lon_max_deg: 0.05, lat_min_deg: 0.0, lat_max_deg: 0.05}
bathymetry: {source: synthetic, seed: 3}
start: {lon_deg: 0.005, lat_deg: 0.025, depth_m: 600}
goal: {lon_deg: 0.045, lat_deg: 0.025, depth_m: 600}
planner:
  populaton: 10
