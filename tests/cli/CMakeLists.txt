# End-to-end tests of the auvplan binary: every *_test.cpp here runs the real executable.
file(GLOB cli_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
auvplan_test(cli_test SOURCES run_cli.cpp ${cli_tests} DEPS auvplan_core GDAL::GDAL)
add_dependencies(cli_test auvplan)
