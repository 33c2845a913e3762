# Git commit for provenance; re-read at configure time (setup.sh configures on every run).
execute_process(COMMAND git describe --always --dirty --abbrev=10
                WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}" OUTPUT_VARIABLE AUVPLAN_GIT_COMMIT
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT AUVPLAN_GIT_COMMIT)
  set(AUVPLAN_GIT_COMMIT unknown)
endif()
configure_file(version.cpp.in "${CMAKE_CURRENT_BINARY_DIR}/version.cpp" @ONLY)

auvplan_module(core
  SOURCES atomic_file.cpp geo.cpp parallel.cpp progress.cpp rng.cpp "${CMAKE_CURRENT_BINARY_DIR}/version.cpp"
  DEPS Eigen3::Eigen fmt::fmt Threads::Threads)
