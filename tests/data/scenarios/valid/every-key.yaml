# Every key of the format with a value different from its default.
name: "every key: \"quoted\""
description: |
  Two lines
  of description.
region: {lon_min_deg: -158.5, lon_max_deg: -157.25, lat_min_deg: 20.125, lat_max_deg: 21.75}
bathymetry:
  source: synthetic
  seed: 18446744073709551615
  base_depth_m: 2500.5
  roughness_m: 0
  random_seamounts: 3
  resolution: 65
  features:
    - {kind: seamount, u: 0.25, v: 0.75, height_m: 1200, width: 0.05}
    - {kind: ridge, u: 0.1, v: 0.1, u2: 0.9, v2: 0.3, height_m: 800, width: 0.02}
    - {kind: canyon, u: 0, v: 1, u2: 1, v2: 0, height_m: 300, width: 0.1}
start: {lon_deg: -158.4, lat_deg: 20.2, depth_m: 0.1}
goal: {lon_deg: -157.3, lat_deg: 21.7, depth_m: 1234.5678}
frame: {horizontal_compression: 111.12}
path: {route_points: 12, samples_per_segment: 4}
cost: {length_weight: 0.3, danger_weight: 0.7, collision_cost: 1e6}
vehicle:
  min_clearance_m: 35.5
  max_depth_m: 3000
  max_pitch_deg: 25
  min_turn_radius_m: 800
  min_depth_m: 0.05
  speed_m_s: 1.8
operators:
  excluding: false
  contracting: false
  resistance: 0.3
  contracting_sweeps: 3
  contracting_rule: midpoint_fraction
planner:
  profile: recommended
  algorithms: [ga, pso, fa, amfa, ompl-rrtstar, ompl-bitstar]
  population: 25
  evaluations: 5e4
  runs: 30
  seed: 2015
  use_improve: false
  amfa:
    beta0: 0.5
    gamma_begin: 0.1
    gamma_end: 0.2
    alpha_begin: 1.5
    alpha_end: 0.05
    step: root_d
    attraction: literal
    distance: normalized
    autonomous_flight: false
    brightest: stay
    evaluation: each_sweep
    repair: baldwinian
    update: jacobi
  fa: {beta0: 2, gamma: 0.01, alpha: 0.25, distance: normalized, evaluation: each_sweep}
  pso:
    inertia: 0.5
    cognitive: 2
    social: 2.05
    max_velocity_fraction: 0.2
    velocity_limit: half_range
    repair: baldwinian
  ga:
    bits_per_variable: 16
    crossover_rate: 0.9
    mutation_rate: 0.01
    mutation: per_bit
    elitism: false
    fitness: inverse
  ompl:
    time_limit_s: 2.5
    match_time_of: pso
    max_states_checked: 200000
    simplify: true
    simplify_share: 0.3
    motion_step_m: 4
    safety_margin_m: 2
    range_m: 50
render:
  width_px: 800
  height_px: 600
  camera: {azimuth_deg: -45, elevation_deg: 60, distance: 3}
  vertical_exaggeration: 10
  colormap: viridis
  contour_interval_m: 250
  show_contours: false
