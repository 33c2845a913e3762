file(GLOB report_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
if(report_tests)
  auvplan_test(report_test SOURCES ${report_tests} DEPS auvplan_report nlohmann_json::nlohmann_json)
endif()
