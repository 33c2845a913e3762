# tiny-ridge with the start 1200 m deep, below the ~1000 m seabed: `plan` must report
# status invalid_start (a result, exit 1), not crash and not optimise.
name: invalid-start
region: {lon_min_deg: 0.0, lon_max_deg: 0.05, lat_min_deg: 0.0, lat_max_deg: 0.05}
bathymetry:
  source: synthetic
  seed: 3
  base_depth_m: 1000
  roughness_m: 20
  resolution: 33
start: {lon_deg: 0.005, lat_deg: 0.025, depth_m: 1200}
goal: {lon_deg: 0.045, lat_deg: 0.025, depth_m: 600}
path:
  route_points: 4
planner:
  population: 10
  evaluations: 200
