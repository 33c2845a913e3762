auvplan_test(report_test SOURCES page_html_test.cpp reproduction_test.cpp suite_content_test.cpp DEPS auvplan_report nlohmann_json::nlohmann_json)
