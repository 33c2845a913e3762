# The auvplan binary: main plus one thin file per subcommand (flags in, app:: pipeline, summary out).
add_library(auvplan_cli STATIC args.cpp figure_flags.cpp output.cpp
  check_command.cpp plan_command.cpp bench_command.cpp render_command.cpp report_command.cpp
  compare_command.cpp sweep_command.cpp merge_command.cpp)
target_include_directories(auvplan_cli PRIVATE "${PROJECT_BINARY_DIR}/include-private/cli")
file(MAKE_DIRECTORY "${PROJECT_BINARY_DIR}/include-private/cli")
if(NOT EXISTS "${PROJECT_BINARY_DIR}/include-private/cli/cli")
  file(CREATE_LINK "${CMAKE_CURRENT_SOURCE_DIR}" "${PROJECT_BINARY_DIR}/include-private/cli/cli" SYMBOLIC)
endif()
target_link_libraries(auvplan_cli PUBLIC auvplan_core auvplan_scenario auvplan_app auvplan_compare)
auvplan_target_defaults(auvplan_cli)

add_executable(auvplan main.cpp)
target_link_libraries(auvplan PRIVATE auvplan_cli)
target_include_directories(auvplan PRIVATE "${PROJECT_BINARY_DIR}/include-private/cli")
auvplan_target_defaults(auvplan)
install(TARGETS auvplan RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
