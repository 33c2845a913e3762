# One cost weight given: the other is 1 minus it (eq. 6); a single algorithm id as a scalar.
region: {lon_min_deg: 0, lon_max_deg: 1, lat_min_deg: 0, lat_max_deg: 1}
bathymetry: {source: synthetic}
start: {lon_deg: 0.1, lat_deg: 0.1, depth_m: 500}
goal: {lon_deg: 0.9, lat_deg: 0.9, depth_m: 500}
cost: {length_weight: 0.8}
planner: {algorithms: pso, evaluations: 1000.0, seed: +7}
