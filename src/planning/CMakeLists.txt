# Path encoding, cost, obstacle test, operators, final check and the planner (paper section 4).
auvplan_module(planning
  SOURCES path_options.cpp path_problem.cpp path_geo.cpp path_check.cpp trajectory.cpp profile.cpp
          planner.cpp
  DEPS auvplan_core auvplan_optim auvplan_terrain)
