# Several parts (bench tables, plan result files, figures, pages, compare) are written side by side,
# so the sources are globbed; each file name starts with its part (bench_, plan_, figure_, page_,
# compare_).
file(GLOB report_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
if(report_sources)
  auvplan_module(report SOURCES ${report_sources}
    DEPS auvplan_core auvplan_optim auvplan_terrain auvplan_planning auvplan_scenario auvplan_peers
         auvplan_render
    PRIVATE_DEPS nlohmann_json::nlohmann_json)
else()
  add_library(auvplan_report INTERFACE)
endif()
