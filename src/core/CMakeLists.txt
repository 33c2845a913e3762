# version.cpp carries the git commit for provenance. It is regenerated at every build by
# cmake/write_version.cmake (rewritten only when the commit changes), so an incremental build after
# a commit reports the new commit.
set(version_cpp "${CMAKE_CURRENT_BINARY_DIR}/version.cpp")
add_custom_target(auvplan_version
  COMMAND "${CMAKE_COMMAND}" "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}"
          "-DTEMPLATE=${CMAKE_CURRENT_SOURCE_DIR}/version.cpp.in" "-DOUTPUT=${version_cpp}"
          "-DPROJECT_VERSION=${PROJECT_VERSION}" -P "${PROJECT_SOURCE_DIR}/cmake/write_version.cmake"
  BYPRODUCTS "${version_cpp}"
  COMMENT "Reading the git commit"
  VERBATIM)

auvplan_module(core
  SOURCES atomic_file.cpp csv.cpp frame_check.cpp geo.cpp geo_format.cpp geodesic.cpp html.cpp
          input_limits.cpp memory_budget.cpp output_folder.cpp parallel.cpp progress.cpp rng.cpp
          schema.cpp sha256.cpp text.cpp "${version_cpp}"
  DEPS Eigen3::Eigen fmt::fmt Threads::Threads
  PRIVATE_DEPS PROJ::proj)
add_dependencies(auvplan_core auvplan_version)
