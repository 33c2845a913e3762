auvplan_test(results_test SOURCES bench_results_test.cpp plan_results_test.cpp readers_test.cpp sweep_results_test.cpp
  DEPS auvplan_results nlohmann_json::nlohmann_json)
