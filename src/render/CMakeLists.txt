# Placeholder until the module lands.
add_library(auvplan_render INTERFACE)
