# Figures: scenes and charts built from results, drawn with render, written as PNG files.
auvplan_module(figures
  SOURCES bench_writer.cpp common.cpp contour_labels.cpp contours.cpp convergence.cpp figure_files.cpp
          furniture.cpp length_time.cpp plan_view.cpp profile.cpp relief.cpp spec.cpp style.cpp suite.cpp
          terrain3d.cpp writers.cpp
  PRIVATE_HEADERS contour_labels.h figure_files.h
  DEPS auvplan_core auvplan_render auvplan_terrain auvplan_planning auvplan_scenario auvplan_results
  PRIVATE_DEPS nlohmann_json::nlohmann_json fmt::fmt)
