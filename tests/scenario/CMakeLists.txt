auvplan_test(scenario_test
  SOURCES scenario_loader_test.cpp scenario_errors_test.cpp corpus_replay_test.cpp
          scenario_request_test.cpp scenario_docs_test.cpp
  DEPS auvplan_scenario
  LABELS sanitize)
