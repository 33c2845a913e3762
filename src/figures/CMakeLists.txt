# Figures: scenes and charts built from results, drawn with render, written as PNG files.
auvplan_module(figures
  SOURCES common.cpp contours.cpp convergence.cpp length_time.cpp plan_view.cpp profile.cpp
          suite.cpp terrain3d.cpp writers.cpp
  DEPS auvplan_core auvplan_render auvplan_terrain auvplan_planning auvplan_scenario auvplan_results
  PRIVATE_DEPS nlohmann_json::nlohmann_json fmt::fmt)
