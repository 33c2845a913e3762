# One library per module; the link lists enforce the layering in ARCHITECTURE.md:
#   core -> optim -> terrain -> planning -> scenario -> peers -> results -> figures -> report -> app
#   -> cli;  render -> core;  compare -> core, render.
add_subdirectory(core)
add_subdirectory(stats)
add_subdirectory(optim)
add_subdirectory(terrain)
add_subdirectory(planning)
add_subdirectory(scenario)
add_subdirectory(render)
add_subdirectory(peers)
add_subdirectory(results)
add_subdirectory(figures)
add_subdirectory(report)
add_subdirectory(compare)
add_subdirectory(app)
add_subdirectory(cli)
