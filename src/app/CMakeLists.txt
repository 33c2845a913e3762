# The application layer: the plan, bench, render and report pipelines, written once; the CLI and
# the report call them.
auvplan_module(app
  SOURCES build_report.cpp render_folder.cpp run_bench.cpp run_plan.cpp sweep.cpp
  DEPS auvplan_core auvplan_optim auvplan_terrain auvplan_planning auvplan_scenario auvplan_peers
       auvplan_render auvplan_results auvplan_figures auvplan_report
  PRIVATE_DEPS fmt::fmt)
