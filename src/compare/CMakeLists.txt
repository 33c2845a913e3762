# Visual and numeric regression: image metrics, JSON diffs, folder verdicts and their page. Needs
# only images and JSON, so it links core and render alone.
auvplan_module(compare
  SOURCES folders.cpp image.cpp json.cpp
  DEPS auvplan_core auvplan_render
  PRIVATE_DEPS nlohmann_json::nlohmann_json fmt::fmt)
