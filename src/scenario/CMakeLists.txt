# Placeholder until the module lands.
add_library(auvplan_scenario INTERFACE)
