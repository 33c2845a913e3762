# Both suites are cheap (well under a second each in Release, ~2 s under ASan) and also run under
# ASan+UBSan. terrain_etopo5_test reads the real ETOPO5 file from ferret-datasets (setup installs it).
auvplan_test(terrain_test LABELS sanitize
  SOURCES terrain_test.cpp synthetic_test.cpp grid_file_test.cpp
  DEPS auvplan_terrain GDAL::GDAL)
auvplan_test(terrain_etopo5_test LABELS sanitize SOURCES etopo5_test.cpp DEPS auvplan_terrain)

# The fixture writer (see tests/data/terrain/README.md); not a test.
add_executable(terrain_make_fixture make_fixture.cpp)
target_link_libraries(terrain_make_fixture PRIVATE auvplan_terrain)
target_compile_definitions(terrain_make_fixture PRIVATE AUVPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
auvplan_target_defaults(terrain_make_fixture)
