# Scenario files: plain structs and the YAML loader (the only place yaml-cpp is used).
auvplan_module(scenario
  SOURCES scenario_loader.cpp scenario_request.cpp scenario_schema.cpp
  DEPS auvplan_core auvplan_optim auvplan_terrain auvplan_planning
  PRIVATE_DEPS yaml-cpp fmt::fmt)
