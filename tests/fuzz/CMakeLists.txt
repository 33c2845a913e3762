# Fuzz targets of everything that reads untrusted bytes. Each is always built as a plain replay
# of its corpus (a ctest, run under ASan+UBSan too); with AUVPLAN_FUZZ=ON and clang
# (scripts/fuzz.sh) also as a libFuzzer binary.
#
# auvplan_fuzz_target(NAME CORPUS DIR DEPS libs...): NAME.cpp, replayed by NAME_replay over
# tests/fuzz/DIR.
function(auvplan_fuzz_target name)
  cmake_parse_arguments(ARG "" "CORPUS" "DEPS" ${ARGN})
  add_executable(${name}_replay ${name}.cpp replay_main.cpp)
  target_link_libraries(${name}_replay PRIVATE ${ARG_DEPS})
  # Like the tests, fuzz targets may reach into private headers (cli/args.h).
  target_include_directories(${name}_replay PRIVATE "${PROJECT_SOURCE_DIR}/src")
  target_compile_definitions(${name}_replay PRIVATE AUVPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  auvplan_target_defaults(${name}_replay)
  add_test(NAME ${name}_replay COMMAND ${name}_replay "${CMAKE_CURRENT_SOURCE_DIR}/${ARG_CORPUS}")
  set_tests_properties(${name}_replay PROPERTIES LABELS "sanitize;fuzz")
  if(AUVPLAN_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
      message(FATAL_ERROR "AUVPLAN_FUZZ needs clang (libFuzzer); configure with CXX=clang++")
    endif()
    add_executable(${name} ${name}.cpp)
    target_link_libraries(${name} PRIVATE ${ARG_DEPS})
    target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}/src")
    target_compile_definitions(${name} PRIVATE AUVPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    auvplan_target_defaults(${name})
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  endif()
endfunction()

# The scenario loader (its corpus predates the others and keeps its folder name).
auvplan_fuzz_target(scenario_loader_fuzz CORPUS corpus DEPS auvplan_scenario)
# The GDAL-backed bathymetry reader over small rasters.
auvplan_fuzz_target(grid_reader_fuzz CORPUS corpus-grid DEPS auvplan_terrain GDAL::GDAL)
# The classic netCDF header parser of the truncation check.
auvplan_fuzz_target(netcdf_header_fuzz CORPUS corpus-netcdf DEPS auvplan_terrain)
# PNG decoding and the image comparison of `auvplan compare`.
auvplan_fuzz_target(png_compare_fuzz CORPUS corpus-png DEPS auvplan_compare)
# Every reader of auvplan's own result files (result.json, bench CSVs and summary.json,
# report-inputs.json, compare's JSON diff).
auvplan_fuzz_target(result_readers_fuzz CORPUS corpus-readers DEPS auvplan_results auvplan_compare)
# Command-line parsing.
auvplan_fuzz_target(args_fuzz CORPUS corpus-args DEPS auvplan_cli)
