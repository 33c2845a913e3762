# The auvplan binary: main plus one file per subcommand.
add_library(auvplan_cli STATIC args.cpp
  check_command.cpp plan_command.cpp bench_command.cpp render_command.cpp report_command.cpp
  compare_command.cpp)
target_include_directories(auvplan_cli PUBLIC "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(auvplan_cli PUBLIC auvplan_core
  auvplan_optim auvplan_terrain auvplan_planning auvplan_scenario auvplan_render auvplan_peers
  auvplan_report)
auvplan_target_defaults(auvplan_cli)

add_executable(auvplan main.cpp)
target_link_libraries(auvplan PRIVATE auvplan_cli)
auvplan_target_defaults(auvplan)
