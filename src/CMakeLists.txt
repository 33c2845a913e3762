# One library per module; the link lists enforce the layering in ARCHITECTURE.md:
#   core -> optim -> terrain -> planning -> scenario -> report -> cli ; render -> core only.
add_subdirectory(core)
add_subdirectory(optim)
add_subdirectory(terrain)
add_subdirectory(planning)
add_subdirectory(scenario)
add_subdirectory(render)
add_subdirectory(peers)
add_subdirectory(report)
add_subdirectory(cli)
