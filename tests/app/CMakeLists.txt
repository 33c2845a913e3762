auvplan_test(app_test SOURCES build_report_test.cpp plan_outputs_test.cpp shipped_scenarios_test.cpp suite_test.cpp sweep_test.cpp DEPS auvplan_app nlohmann_json::nlohmann_json)
