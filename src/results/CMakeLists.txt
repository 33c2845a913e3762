# Result files: what `plan` and `bench` write into a result folder, and reading them back.
auvplan_module(results
  SOURCES algorithm_json.cpp bench_readers.cpp bench_results.cpp paper_values.cpp plan_results.cpp
          result_inputs.cpp sweep_analysis.cpp sweep_results.cpp
  PRIVATE_HEADERS algorithm_json.h
  DEPS auvplan_core auvplan_stats auvplan_optim auvplan_terrain auvplan_planning auvplan_scenario auvplan_peers
  PRIVATE_DEPS nlohmann_json::nlohmann_json fmt::fmt)
