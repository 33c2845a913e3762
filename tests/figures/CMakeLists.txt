auvplan_test(figures_test
  SOURCES data_test.cpp length_time_test.cpp render_test.cpp style_test.cpp suite_test.cpp writers_test.cpp
  DEPS auvplan_figures nlohmann_json::nlohmann_json)
