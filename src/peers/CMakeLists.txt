# Peers for side-by-side comparisons (issue 8): OMPL path planners on our seabed model and obstacle
# test, pagmo2 optimizers on our benchmark functions. Both are real dependencies (scripts/setup.sh
# installs them); OMPL and pagmo headers stay inside this module's .cpp files.
find_package(ompl QUIET)
if(NOT OMPL_FOUND)
  message(FATAL_ERROR
    "auvplan_peers needs OMPL (Debian package libompl-dev, plus libboost-filesystem-dev and "
    "libboost-system-dev), which was not found. Run scripts/setup.sh to install every dependency.")
endif()
find_package(Pagmo QUIET)
if(NOT Pagmo_FOUND)
  message(FATAL_ERROR
    "auvplan_peers needs pagmo2 (Debian package libpagmo-dev), which was not found. Run "
    "scripts/setup.sh to install every dependency.")
endif()

auvplan_module(peers
  SOURCES metrics.cpp ompl_planners.cpp pagmo_optimizers.cpp peer_ids.cpp peer_planner.cpp
  DEPS auvplan_core auvplan_optim auvplan_terrain auvplan_planning auvplan_scenario
  PRIVATE_DEPS Pagmo::pagmo ${OMPL_LIBRARIES})
# OMPL has no imported target in 1.5.2; SYSTEM keeps its headers out of our -Werror warnings.
target_include_directories(auvplan_peers SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
