# OMPL's and pagmo's own code is not ours to sanitise (and OMPL's boost dependencies make ASan runs
# noisy), so the peers suite runs in the plain build only.
auvplan_test(peers_test
  SOURCES metrics_test.cpp ompl_planners_test.cpp peer_planner_test.cpp pagmo_optimizers_test.cpp
  DEPS auvplan_peers)
