auvplan_test(planning_test LABELS sanitize
  SOURCES path_problem_test.cpp path_geo_test.cpp path_check_test.cpp planner_test.cpp trajectory_test.cpp
  DEPS auvplan_planning)
